# Tests of the UGV planner library (components/ugv_planner): every *_test.cc here
# is one test executable, ugv_<name>, on synthetic scans from tunnel_scan.h; and
# ugv_sim_worlds_test on the simulator's scans of the world files.
flisp_library(flisp_ugv_tunnel_scan SOURCES tunnel_scan.cc LIBS flisp_ugv_planner)

file(GLOB ugv_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER ugv_tests EXCLUDE REGEX "/sim_worlds_test\\.cc$")
foreach(test_source ${ugv_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(ugv_${test_name} SOURCES ${test_source}
    LIBS flisp_ugv_planner flisp_ugv_planner_config flisp_ugv_tunnel_scan flisp_test_support
      flisp_point_cloud_utils
    LABELS ugv_planner TIMEOUT 60)
endforeach()

# The planner on simulated OS1-64 sweeps of the shipped world files (sim_scan.h):
# the closed-loop mission's failures, frame by frame.
flisp_test(ugv_sim_worlds_test SOURCES sim_worlds_test.cc sim_scan.cc
  LIBS flisp_ugv_planner flisp_sim_lidar flisp_sim_world flisp_point_cloud_utils
  LABELS ugv_planner TIMEOUT 120)

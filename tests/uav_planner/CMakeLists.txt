# Tests of the UAV planner library (components/uav_planner): every *_test.cc here
# is one test executable, uav_<name>, on synthetic clouds and on simulated OS1-64
# sweeps of the world files (sim_frames.h) with the UGV planner's path.
flisp_library(flisp_uav_sim_frames SOURCES sim_frames.cc
  LIBS flisp_ugv_planner flisp_sim_lidar flisp_sim_world flisp_point_cloud_utils)

file(GLOB uav_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${uav_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(uav_${test_name} SOURCES ${test_source}
    LIBS flisp_uav_planner flisp_uav_planner_config flisp_uav_sim_frames flisp_test_support
    LABELS uav_planner TIMEOUT 120)
endforeach()

# The uav/flisp_planner component hosted by the framework. DDS domains 110-114,
# its lintel memory 187-188.
flisp_test(uav_planner_component_test SOURCES component/uav_planner_component_test.cc
  LIBS flisp_runtime flisp_test_support flisp_uav_sim_frames LABELS uav_planner TIMEOUT 120)
flisp_link_components(uav_planner_component_test)
flisp_test(uav_lintel_memory_component_test SOURCES component/lintel_memory_component_test.cc
  LIBS flisp_runtime flisp_test_support flisp_uav_sim_frames LABELS uav_planner TIMEOUT 120)
flisp_link_components(uav_lintel_memory_component_test)

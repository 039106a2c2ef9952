# Multi-process tests: each starts real `flisp` processes from a deployment file
# on its own DDS domain id and waits on conditions, never on fixed sleeps.
file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER integration_tests EXCLUDE REGEX "/fault_[^/]*_test\\.cc$")  # registered below
foreach(test_source ${integration_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(integration_${test_name} SOURCES ${test_source}
    LIBS flisp_runtime flisp_test_support LABELS integration TIMEOUT 600)
  add_dependencies(integration_${test_name} flisp)
endforeach()
# The swap test writes its PCD file with PCL, the independent implementation.
target_link_libraries(integration_component_swap_test PRIVATE ${PCL_LIBRARIES})
target_include_directories(integration_component_swap_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# The demo test checks `flisp topic hz` against the producer's 10 Hz. Run beside
# the mission benchmarks on two cores, the clouds reached the tool in bunches and it
# read 14.7 Hz over its 2.5 s window, so the test runs alone.
set_tests_properties(integration_two_process_demo_test PROPERTIES RUN_SERIAL TRUE)
# Two hosts in network namespaces (needs root and `ip netns`, else exits 77: skipped);
# it reads the recordings it makes. Its processes load both cores: run alone.
target_link_libraries(integration_two_host_test PRIVATE flisp_recording)
set_tests_properties(integration_two_host_test PROPERTIES SKIP_RETURN_CODE 77 LABELS "integration;network"
  TIMEOUT 420 RUN_SERIAL TRUE)
# Fault tests (docs/faults.md), DDS domains 220-222 (and 209: tests/core/clock_skew_test.cc); each links only the
# components it runs. fault_flisp: flisp's run and launch with the demo
# components and the test-only test/fault_relay (fault_flisp_main.cc).
add_executable(fault_flisp fault_flisp_main.cc ${PROJECT_SOURCE_DIR}/apps/flisp/run_command.cc
  ${PROJECT_SOURCE_DIR}/apps/flisp/launch_command.cc ${PROJECT_SOURCE_DIR}/apps/flisp/signals.cc)
target_include_directories(fault_flisp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fault_flisp PRIVATE ${FLISP_WARNINGS})
target_link_libraries(fault_flisp PRIVATE flisp_runtime flisp_supervisor
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_demo_components>")
foreach(test_name fault_component_throw_test fault_clock_skew_test)
  flisp_test(integration_${test_name} SOURCES ${test_name}.cc
    LIBS flisp_runtime flisp_test_support LABELS integration fault TIMEOUT 300)
  add_dependencies(integration_${test_name} fault_flisp)
endforeach()
# The LiDAR stop: the simulated UGV, its LiDAR, the planner and the follower in one process.
flisp_test(integration_fault_lidar_stop_test SOURCES fault_lidar_stop_test.cc
  LIBS flisp_runtime flisp_test_support LABELS integration fault TIMEOUT 600)
foreach(lib flisp_sim_clock flisp_sim_ugv_component flisp_sim_lidar_component
        flisp_ugv_planner_component flisp_trajectory_follower_components)
  target_link_libraries(integration_fault_lidar_stop_test PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${lib}>")
endforeach()

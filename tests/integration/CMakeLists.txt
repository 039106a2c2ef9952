# Multi-process tests: each starts real `flisp` processes from a deployment file
# on its own DDS domain id and waits on conditions, never on fixed sleeps.
file(GLOB integration_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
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

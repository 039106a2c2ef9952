# Tests of the ROS 1 bag reader and import (components/rosbag) on bags written
# by Debian's python3-rosbag, the independent implementation (formats.md):
# rosbag_make_bags runs make_test_bags.py (a ctest fixture), then every
# *_test.cc is one executable, rosbag_<name>, comparing with the JSON it wrote.
set(FLISP_ROSBAG_PYTHON /usr/bin/python3 CACHE FILEPATH "a python with Debian's python3-rosbag and python3-sensor-msgs")
set(rosbag_test_bags ${CMAKE_CURRENT_BINARY_DIR}/bags)
add_test(NAME rosbag_make_bags
  COMMAND ${FLISP_ROSBAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_test_bags.py ${rosbag_test_bags})
set_tests_properties(rosbag_make_bags PROPERTIES FIXTURES_SETUP rosbag_bags TIMEOUT 60 LABELS rosbag)

flisp_library(flisp_rosbag_test_files SOURCES bag_test_files.cc LIBS flisp_core Catch2::Catch2)
target_compile_definitions(flisp_rosbag_test_files PRIVATE ROSBAG_TEST_BAGS="${rosbag_test_bags}")

file(GLOB rosbag_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${rosbag_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(rosbag_${test_name} SOURCES ${test_source}
    LIBS flisp_rosbag_import flisp_rosbag_test_files flisp_introspection flisp_test_support
    LABELS rosbag TIMEOUT 120)
  set_tests_properties(rosbag_${test_name} PROPERTIES FIXTURES_REQUIRED rosbag_bags)
endforeach()
add_dependencies(rosbag_bag_command_test flisp)
# The import writes MCAP, checked by the MCAP project's reader as in tests/recording.
target_sources(rosbag_bag_import_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/recording/independent_check.cc)
target_link_libraries(rosbag_bag_import_test PRIVATE flisp_recording)
add_dependencies(rosbag_bag_import_test flisp mcap_dump)
target_link_libraries(rosbag_bag_replay_test PRIVATE flisp_replay)

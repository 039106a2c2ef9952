# Tests of components/mavlink (MAVLink 2 frames, parser, messages, PX4 helpers):
# every *_test.cc is one executable, mavlink_<name>. The independent check runs
# tests/node/check_mavlink.mjs (node-mavlink) as a child process.
file(GLOB mavlink_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${mavlink_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(mavlink_${test_name} SOURCES ${test_source} mavlink_fields.cc
    LIBS flisp_mavlink flisp_test_support LABELS mavlink TIMEOUT 60)
endforeach()

# Tests of components/recording (MCAP writer, reader, recovery, recorder) and of
# `flisp record` / `flisp info` run as child processes. DDS domains 210-214.
set(recording_unit_tests mcap_roundtrip_test mcap_independent_test mcap_malformed_test mcap_recover_test recorder_test topic_filter_test gap_detector_test)
foreach(test_name ${recording_unit_tests})
  flisp_test(recording_${test_name} SOURCES ${test_name}.cc mcap_test_files.cc independent_check.cc
    LIBS flisp_recording flisp_test_support LABELS recording TIMEOUT 120)
endforeach()

# Our reader's view of a file, for comparison with @mcap/core (tests/node/check_mcap.mjs).
add_executable(mcap_dump mcap_dump.cc)
target_include_directories(mcap_dump PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(mcap_dump PRIVATE ${FLISP_WARNINGS})
target_link_libraries(mcap_dump PRIVATE flisp_recording)
add_dependencies(recording_mcap_independent_test mcap_dump)
add_dependencies(recording_mcap_recover_test mcap_dump)

# `flisp record` / `flisp info` as child processes against `flisp run`.
flisp_test(recording_record_command_test SOURCES record_command_test.cc independent_check.cc
  LIBS flisp_recording flisp_test_support LABELS recording TIMEOUT 300)
add_dependencies(recording_record_command_test flisp mcap_dump)

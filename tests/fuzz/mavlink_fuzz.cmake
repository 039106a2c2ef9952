# Fuzzing the MAVLink 2 parser (components/mavlink) with the standalone driver:
# ctest fuzz_mavlink_short runs the seeds (made in code by the library's
# encoder) and deterministic mutations for ~15 s; with FLISP_FUZZ=ON and clang,
# mavlink_fuzzer is the instrumented libFuzzer build.
flisp_fuzz_driver(mavlink_fuzz_driver mavlink_fuzz.cc LIBS flisp_mavlink)
add_test(NAME fuzz_mavlink_short
  COMMAND mavlink_fuzz_driver --seconds 15 --mutations 3000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/mavlink_fuzz_crash.bin)
set_tests_properties(fuzz_mavlink_short PROPERTIES TIMEOUT 120 LABELS fuzz PASS_REGULAR_EXPRESSION "no crash")

if(FLISP_FUZZ)
  get_target_property(fuzz_mavlink_sources flisp_mavlink SOURCES)
  add_executable(mavlink_fuzzer mavlink_fuzz.cc ${fuzz_mavlink_sources})
  target_include_directories(mavlink_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(mavlink_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(mavlink_fuzzer PRIVATE ${fuzz_flags})
endif()

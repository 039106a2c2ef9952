# Fuzzing the monitor's login and command routes (components/monitor_web/
# operator_api.h) and base64 decoding with the standalone driver: ctest
# fuzz_operator_api_short runs the seeds and mutations for ~10 s.
flisp_fuzz_driver(operator_api_fuzz_driver operator_api_fuzz.cc LIBS flisp_monitor_web)
add_test(NAME fuzz_operator_api_short
  COMMAND operator_api_fuzz_driver --seconds 10 --mutations 1000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/operator_api_fuzz_crash.bin)
set_tests_properties(fuzz_operator_api_short PROPERTIES TIMEOUT 120 LABELS "fuzz;monitor_web" PASS_REGULAR_EXPRESSION "no crash")

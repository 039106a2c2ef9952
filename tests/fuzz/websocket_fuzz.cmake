# Fuzzing what the monitor's server reads (components/monitor_web: HTTP
# requests, WebSocket client frames) with the standalone driver: ctest
# fuzz_websocket_short runs the seeds (made in code) and deterministic
# mutations for ~15 s; with FLISP_FUZZ=ON and clang, websocket_fuzzer is the
# instrumented libFuzzer build.
flisp_fuzz_driver(websocket_fuzz_driver websocket_fuzz.cc LIBS flisp_monitor_web)
add_test(NAME fuzz_websocket_short
  COMMAND websocket_fuzz_driver --seconds 15 --mutations 3000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/websocket_fuzz_crash.bin)
set_tests_properties(fuzz_websocket_short PROPERTIES TIMEOUT 120 LABELS "fuzz;monitor_web" PASS_REGULAR_EXPRESSION "no crash")

if(FLISP_FUZZ)
  add_executable(websocket_fuzzer websocket_fuzz.cc ${PROJECT_SOURCE_DIR}/components/monitor_web/http_request.cc
    ${PROJECT_SOURCE_DIR}/components/monitor_web/websocket_frame.cc ${PROJECT_SOURCE_DIR}/components/monitor_web/websocket_reader.cc)
  target_include_directories(websocket_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(websocket_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(websocket_fuzzer PRIVATE ${fuzz_flags})
endif()

# Fuzzing the simulated PX4 and the UAV bridge on frames from the network
# (components/sim_px4, components/mavlink_bridge): ctest fuzz_mavlink_peers_short
# runs the seeds (made in code from both sides' real traffic) and
# deterministic mutations for ~15 s; with FLISP_FUZZ=ON and clang,
# mavlink_peers_fuzzer is the instrumented libFuzzer build.
flisp_fuzz_driver(mavlink_peers_fuzz_driver mavlink_peers_fuzz.cc LIBS px4_offboard_emulator flisp_mavlink_bridge)
add_test(NAME fuzz_mavlink_peers_short
  COMMAND mavlink_peers_fuzz_driver --seconds 15 --mutations 2000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/mavlink_peers_fuzz_crash.bin)
set_tests_properties(fuzz_mavlink_peers_short PROPERTIES TIMEOUT 120 LABELS fuzz PASS_REGULAR_EXPRESSION "no crash")

if(FLISP_FUZZ)
  get_target_property(fuzz_peers_sources px4_offboard_emulator SOURCES)
  get_target_property(fuzz_bridge_sources flisp_mavlink_bridge SOURCES)
  get_target_property(fuzz_mavlink_lib_sources flisp_mavlink SOURCES)
  list(TRANSFORM fuzz_peers_sources PREPEND ${PROJECT_SOURCE_DIR}/components/sim_px4/)
  list(TRANSFORM fuzz_bridge_sources PREPEND ${PROJECT_SOURCE_DIR}/components/mavlink_bridge/)
  add_executable(mavlink_peers_fuzzer mavlink_peers_fuzz.cc ${fuzz_peers_sources} ${fuzz_bridge_sources} ${fuzz_mavlink_lib_sources})
  target_include_directories(mavlink_peers_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(mavlink_peers_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(mavlink_peers_fuzzer PRIVATE ${fuzz_flags})
  target_link_libraries(mavlink_peers_fuzzer PRIVATE Eigen3::Eigen)
endif()

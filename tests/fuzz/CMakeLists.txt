# Every fuzz target (a file defining LLVMFuzzerTestOneInput and fuzz_target(),
# fuzz_target.h) is built with the one standalone driver, fuzz_driver.cc, that
# ctest runs; with FLISP_FUZZ=ON and clang, the instrumented libFuzzer builds
# link the target file alone (libFuzzer's main never calls fuzz_target()).
#   flisp_fuzz_driver(NAME TARGET_SOURCE [LIBS lib...])
function(flisp_fuzz_driver name target_source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LIBS")
  add_executable(${name} ${target_source} fuzz_driver.cc fuzz_mutate.cc)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FLISP_WARNINGS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS})
endfunction()

# Fuzzing the PCD path (components/pcd_io, then the UGV planner): pcd_fuzz.cc is
# a libFuzzer target, built two ways (docs/build.md, "Fuzzing"):
#  - always, with the standalone driver: ctest fuzz_pcd_short runs the seed
#    corpus (corpus/pcd/) and deterministic mutations for ~25 s;
#  - with FLISP_FUZZ=ON and clang: pcd_fuzzer, instrumented (libFuzzer, ASan, UBSan).
flisp_fuzz_driver(pcd_fuzz_driver pcd_fuzz.cc LIBS flisp_pcd_io flisp_ugv_planner)
add_test(NAME fuzz_pcd_short
  COMMAND pcd_fuzz_driver --seconds 25 --mutations 1000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/pcd_fuzz_crash.pcd ${CMAKE_CURRENT_SOURCE_DIR}/corpus/pcd)
set_tests_properties(fuzz_pcd_short PROPERTIES TIMEOUT 120 LABELS fuzz
  PASS_REGULAR_EXPRESSION "no crash")

option(FLISP_FUZZ "build pcd_fuzzer, a libFuzzer target (needs CXX=clang++)" OFF)
if(FLISP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FLISP_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
  endif()
  # The loader's and the planner's own sources, instrumented; PCL's reader is a
  # system library (not instrumented, but ASan checks its memcpy and allocations).
  get_target_property(fuzz_pcd_io_sources flisp_pcd_io SOURCES)
  get_target_property(fuzz_planner_sources flisp_ugv_planner SOURCES)
  set(FLISP_FUZZ_FLAGS "-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
    CACHE STRING "compile and link flags of pcd_fuzzer (add e.g. -fno-sanitize=float-cast-overflow to fuzz past a known finding)")
  separate_arguments(fuzz_flags UNIX_COMMAND "${FLISP_FUZZ_FLAGS}")
  add_executable(pcd_fuzzer pcd_fuzz.cc ${fuzz_pcd_io_sources} ${fuzz_planner_sources})
  target_include_directories(pcd_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(pcd_fuzzer SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_options(pcd_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(pcd_fuzzer PRIVATE ${fuzz_flags})
  target_link_libraries(pcd_fuzzer PRIVATE Eigen3::Eigen ${PCL_LIBRARIES})
endif()

# Regenerates corpus/pcd/ (not built by default): make_pcd_corpus DIR.
add_executable(make_pcd_corpus EXCLUDE_FROM_ALL make_pcd_corpus.cc pcd_fuzz.cc)
target_include_directories(make_pcd_corpus PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(make_pcd_corpus PRIVATE ${FLISP_WARNINGS})
target_link_libraries(make_pcd_corpus PRIVATE flisp_pcd_test_files flisp_ugv_tunnel_scan)
include(${CMAKE_CURRENT_SOURCE_DIR}/ouster_fuzz.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bag_fuzz.cmake)  # ROS bags: bag_fuzz_driver, fuzz_bag_short
include(${CMAKE_CURRENT_SOURCE_DIR}/mcap_fuzz.cmake)  # the MCAP reader (components/recording)
include(${CMAKE_CURRENT_SOURCE_DIR}/mavlink_fuzz.cmake)  # the MAVLink 2 parser (components/mavlink)
include(${CMAKE_CURRENT_SOURCE_DIR}/websocket_fuzz.cmake)  # HTTP requests and WebSocket frames (components/monitor_web)
include(${CMAKE_CURRENT_SOURCE_DIR}/operator_api_fuzz.cmake)  # the monitor's login and command routes (components/monitor_web)
include(${CMAKE_CURRENT_SOURCE_DIR}/mavlink_peers_fuzz.cmake)  # the simulated PX4 and the UAV bridge (components/sim_px4, mavlink_bridge)

# Fuzzing the MCAP reader (components/recording): mcap_fuzz.cc is a libFuzzer
# target, built two ways, as the PCD one (docs/build.md, "Fuzzing"):
#  - always, with the standalone driver (fuzz_driver.cc): ctest fuzz_mcap_short
#    runs the seed corpus (mcap_corpus/) and deterministic mutations for ~20 s;
#  - with FLISP_FUZZ=ON and clang: mcap_fuzzer, instrumented (libFuzzer, ASan, UBSan).
# mcap_make_corpus DIR regenerates mcap_corpus/ (not built by default).
flisp_fuzz_driver(mcap_fuzz_driver mcap_fuzz.cc LIBS flisp_recording)
add_test(NAME fuzz_mcap_short
  COMMAND mcap_fuzz_driver --seconds 20 --mutations 1000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/mcap_fuzz_crash.mcap ${CMAKE_CURRENT_SOURCE_DIR}/mcap_corpus)
set_tests_properties(fuzz_mcap_short PROPERTIES TIMEOUT 120 LABELS fuzz PASS_REGULAR_EXPRESSION "no crash")

if(FLISP_FUZZ)
  # The reader's own sources, instrumented; zstd, lz4 and zlib are system libraries.
  find_package(ZLIB REQUIRED)
  get_target_property(fuzz_recording_sources flisp_recording SOURCES)
  add_executable(mcap_fuzzer mcap_fuzz.cc ${fuzz_recording_sources})
  target_include_directories(mcap_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(mcap_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(mcap_fuzzer PRIVATE ${fuzz_flags})
  target_link_libraries(mcap_fuzzer PRIVATE ZLIB::ZLIB ${FLISP_ZSTD_LIBRARY} ${FLISP_LZ4_LIBRARY} Threads::Threads)
endif()

add_executable(mcap_make_corpus EXCLUDE_FROM_ALL mcap_make_corpus.cc)
target_include_directories(mcap_make_corpus PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(mcap_make_corpus PRIVATE ${FLISP_WARNINGS})
target_link_libraries(mcap_make_corpus PRIVATE flisp_recording)

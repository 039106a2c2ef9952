# Fuzzing the ROS bag reader and import (components/rosbag; docs/rosbag.md,
# "Fuzzing"), included from tests/fuzz/CMakeLists.txt. bag_fuzz.cc is a
# libFuzzer target built two ways:
#  - always, with the standalone driver (fuzz_driver.cc): ctest fuzz_bag_short
#    runs the seed corpus and deterministic mutations for ~20 s. The corpus is
#    written at test time by python3-rosbag (tests/rosbag/make_test_bags.py
#    --corpus, the fixture fuzz_bag_corpus): small bags, none / bz2 / lz4;
#  - with FLISP_FUZZ=ON and clang: bag_fuzzer, instrumented (libFuzzer, ASan, UBSan).
flisp_fuzz_driver(bag_fuzz_driver bag_fuzz.cc LIBS flisp_rosbag_import)

set(bag_fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/bag)
add_test(NAME fuzz_bag_corpus
  COMMAND ${FLISP_ROSBAG_PYTHON} ${PROJECT_SOURCE_DIR}/tests/rosbag/make_test_bags.py --corpus ${bag_fuzz_corpus})
set_tests_properties(fuzz_bag_corpus PROPERTIES FIXTURES_SETUP bag_fuzz_corpus TIMEOUT 60 LABELS fuzz)
add_test(NAME fuzz_bag_short
  COMMAND bag_fuzz_driver --seconds 20 --mutations 1000000 --seed 1
    --save-crash ${CMAKE_CURRENT_BINARY_DIR}/bag_fuzz_crash.bag ${bag_fuzz_corpus})
set_tests_properties(fuzz_bag_short PROPERTIES TIMEOUT 120 LABELS fuzz FIXTURES_REQUIRED bag_fuzz_corpus
  PASS_REGULAR_EXPRESSION "no crash")

if(FLISP_FUZZ)
  # The reader's and the import's own sources, instrumented; Fast CDR, libbz2
  # and liblz4 are system libraries (not instrumented; ASan checks their memory use).
  find_package(BZip2 REQUIRED)  # its imported target is local to components/rosbag
  get_target_property(fuzz_rosbag_sources flisp_rosbag SOURCES)
  get_target_property(fuzz_rosbag_import_sources flisp_rosbag_import SOURCES)
  list(TRANSFORM fuzz_rosbag_sources PREPEND ${PROJECT_SOURCE_DIR}/components/rosbag/)
  list(TRANSFORM fuzz_rosbag_import_sources PREPEND ${PROJECT_SOURCE_DIR}/components/rosbag/)
  add_executable(bag_fuzzer bag_fuzz.cc ${fuzz_rosbag_sources} ${fuzz_rosbag_import_sources})
  target_include_directories(bag_fuzzer PRIVATE ${PROJECT_SOURCE_DIR} ${LZ4_INCLUDE_DIR})
  target_compile_options(bag_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(bag_fuzzer PRIVATE ${fuzz_flags})
  target_link_libraries(bag_fuzzer PRIVATE flisp_core flisp_point_cloud_utils BZip2::BZip2 ${LZ4_LIBRARY})
endif()

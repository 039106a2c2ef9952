# flisp_introspection: IDL parsing and CDR decoding for generic tools (echo,
# recorder, monitor). Plain C++: no DDS, no third-party headers.
file(GLOB introspection_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_introspection SOURCES ${introspection_sources})

# libFuzzer target over the same sources, instrumented (clang only, not built by
# default): cmake --build <dir> --target introspection_fuzzer
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  add_executable(introspection_fuzzer EXCLUDE_FROM_ALL
    ${PROJECT_SOURCE_DIR}/tests/fuzz/introspection_fuzzer.cc ${introspection_sources})
  target_include_directories(introspection_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(introspection_fuzzer PRIVATE ${FLISP_WARNINGS} ${fuzz_flags})
  target_link_options(introspection_fuzzer PRIVATE ${fuzz_flags})
endif()

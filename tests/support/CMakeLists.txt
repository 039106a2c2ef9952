file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_test_support SOURCES ${support_sources} LIBS flisp_core flisp_supervisor Catch2::Catch2)

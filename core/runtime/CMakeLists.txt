file(GLOB runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_runtime SOURCES ${runtime_sources}
  LIBS flisp_core flisp_introspection flisp_security fastrtps fastcdr Threads::Threads)
target_link_libraries(flisp_runtime PRIVATE yaml-cpp)

# core/: the generic component framework. Nothing here knows about tunnels.
#   flisp_core     component API, parameters, deployment files, registry (no DDS)
#   flisp_runtime  processes, executors, Fast DDS transport, health (core/runtime/)
#   flisp_introspection  IDL parsing and CDR decoding for generic tools
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_core SOURCES ${core_sources} LIBS flisp_msgs flisp_introspection Threads::Threads)
target_link_libraries(flisp_core PRIVATE yaml-cpp)

add_subdirectory(introspection)
add_subdirectory(runtime)
add_subdirectory(supervisor)
add_subdirectory(security)

# flisp_introspection: IDL parsing and CDR decoding for generic tools (echo,
# recorder, monitor). Plain C++: no DDS, no third-party headers.
file(GLOB introspection_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_introspection SOURCES ${introspection_sources})

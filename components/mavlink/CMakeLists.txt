# flisp_mavlink: MAVLink 2 frames and the messages the UAV bridge uses, encoding
# and decoding only (no sockets, no DDS); docs/mavlink.md.
file(GLOB mavlink_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_mavlink SOURCES ${mavlink_sources})

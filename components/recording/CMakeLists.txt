# flisp_recording: MCAP files (mcap_*.h: writer, reader, recovery, summary) and the
# recorder that feeds a writer from a bounded queue (recorder.h). Plain C++, no DDS:
# `flisp record` (apps/flisp/record_command.cc) is the adapter to DDS.
# replay/ holds the player and the component recording/replay (docs/components/replay.md).
find_package(ZLIB REQUIRED)
find_library(FLISP_ZSTD_LIBRARY zstd REQUIRED)
find_library(FLISP_LZ4_LIBRARY lz4 REQUIRED)
file(GLOB recording_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_recording SOURCES ${recording_sources}
  LIBS ZLIB::ZLIB ${FLISP_ZSTD_LIBRARY} ${FLISP_LZ4_LIBRARY} Threads::Threads)
add_subdirectory(replay)

// What `flisp info` shows of a recording, whatever its format: each reader
// fills one (mcap_info.h for MCAP; apps/flisp/info_command.cc maps a ROS bag's
// summary), print_recording_info prints it.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace flisp::recording {

struct RecordingTopicInfo {
  std::string topic;
  std::string type;             ///< schema / message type name
  std::string message_encoding; ///< "cdr", ...
  uint64_t message_count = 0;
};

struct RecordingInfo {
  std::string path;
  std::string format;           ///< "MCAP", ...
  std::string writer;           ///< the library that wrote it
  uint64_t file_size = 0;
  int64_t start_time_ns = 0;
  int64_t end_time_ns = 0;
  uint64_t message_count = 0;
  uint64_t chunk_count = 0;
  std::map<std::string, uint64_t> chunks_by_compression;  ///< "zstd" -> 12, "none" -> 1
  uint64_t compressed_bytes = 0;    ///< chunk payloads as stored
  uint64_t uncompressed_bytes = 0;  ///< and decompressed
  std::vector<RecordingTopicInfo> topics;
  /// Named groups of key/values stored in the file (MCAP Metadata records).
  std::vector<std::pair<std::string, std::map<std::string, std::string>>> metadata;
  /// How the figures were obtained and anything the reader had to work around
  /// ("no summary (...): figures from a scan of the records").
  std::vector<std::string> notes;
};

/// The `flisp info` text: like `ros2 bag info` / `mcap info`.
void print_recording_info(const RecordingInfo& info, std::ostream& out);

}  // namespace flisp::recording

// BagError: a ROS bag that cannot be read, with where and what, e.g.
// "run.bag: byte 4109: chunk record: unknown compression 'zstd' (none, bz2, lz4)"
// or, inside a compressed chunk, "run.bag: byte 812 of the chunk at byte 4109:
// message data record: ...".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace flisp::rosbag {

/// Where in a bag something is.
struct BagLocation {
  std::string file;           ///< path as given, or the name given to a memory buffer
  int64_t byte = -1;          ///< offset in the file, or in the chunk's uncompressed data; -1: none
  int64_t chunk_byte = -1;    ///< file offset of the chunk `byte` lies in; -1: `byte` is in the file
  std::string record;         ///< e.g. "chunk record"; empty when not known

  /// "file: byte N: record", "file: byte N of the chunk at byte K: record", "file".
  std::string to_string() const;
};

/// What is wrong with a bag; what() is "<location>: <message>".
class BagError : public std::runtime_error {
 public:
  BagError(BagLocation where, const std::string& message);
  const BagLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  BagLocation where_;
  std::string message_;
};

}  // namespace flisp::rosbag

// The error every MCAP reader function throws on malformed data: what is wrong,
// in which file, at which byte offset, in which record.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace flisp::recording::mcap {

class McapError : public std::runtime_error {
 public:
  /// `record` is the record's name ("Chunk", "Footer", ...) or "" for file-level
  /// problems (magic, size). what(): "FILE: offset N: RECORD: MESSAGE".
  McapError(const std::string& file, uint64_t offset, const std::string& record,
            const std::string& message);
  const std::string& file() const { return file_; }
  uint64_t offset() const { return offset_; }
  const std::string& record() const { return record_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  uint64_t offset_;
  std::string record_;
  std::string message_;
};

}  // namespace flisp::recording::mcap

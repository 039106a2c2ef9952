// Reads ROS 1 serialized messages (little-endian, packed; strings and variable
// arrays with a u32 length), failing with the byte offset and the field.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace flisp::rosbag {

/// A ROS message that does not decode; offset() is the byte in the message.
class RosDecodeError : public std::runtime_error {
 public:
  RosDecodeError(std::size_t offset, const std::string& message)
      : std::runtime_error("byte " + std::to_string(offset) + " of the message: " + message), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

class RosMessageCursor {
 public:
  RosMessageCursor(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::size_t offset() const { return pos_; }
  uint8_t u8(const char* field) { return *take(1, field); }
  uint32_t u32(const char* field);
  double f64(const char* field);
  /// A string of at most `max_size` bytes (the bound of the flisp field it fills).
  std::string string(const char* field, std::size_t max_size);
  /// `count` raw bytes.
  const uint8_t* bytes(std::size_t count, const char* field) { return take(count, field); }
  /// Throws when bytes are left over (a message longer than its type).
  void expect_end() const;
  [[noreturn]] void fail(const std::string& message) const { throw RosDecodeError(pos_, message); }

 private:
  const uint8_t* take(std::size_t count, const char* field);

  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace flisp::rosbag

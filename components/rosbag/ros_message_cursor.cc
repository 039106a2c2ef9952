#include "components/rosbag/ros_message_cursor.h"

#include <cstring>

namespace flisp::rosbag {

const uint8_t* RosMessageCursor::take(std::size_t count, const char* field) {
  if (count > size_ - pos_) {
    fail(std::string(field) + ": needs " + std::to_string(count) + " bytes, the message has " +
         std::to_string(size_ - pos_) + " left (truncated)");
  }
  const uint8_t* at = data_ + pos_;
  pos_ += count;
  return at;
}

uint32_t RosMessageCursor::u32(const char* field) {
  const uint8_t* b = take(4, field);
  return static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 | static_cast<uint32_t>(b[2]) << 16 |
         static_cast<uint32_t>(b[3]) << 24;
}

double RosMessageCursor::f64(const char* field) {
  const uint8_t* b = take(8, field);
  uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = bits << 8 | b[i];
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::string RosMessageCursor::string(const char* field, std::size_t max_size) {
  const std::size_t start = pos_;
  const uint32_t length = u32(field);
  if (length > max_size) {
    pos_ = start;
    fail(std::string(field) + ": " + std::to_string(length) + " bytes, longer than the " +
         std::to_string(max_size) + " the flisp type holds");
  }
  const uint8_t* text = take(length, field);
  return std::string(reinterpret_cast<const char*>(text), length);
}

void RosMessageCursor::expect_end() const {
  if (pos_ != size_) {
    throw RosDecodeError(pos_, std::to_string(size_ - pos_) + " bytes left over after the last field");
  }
}

}  // namespace flisp::rosbag

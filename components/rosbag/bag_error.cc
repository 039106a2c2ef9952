#include "components/rosbag/bag_error.h"

#include <utility>

namespace flisp::rosbag {

std::string BagLocation::to_string() const {
  std::string text = file;
  if (byte >= 0) {
    text += ": byte " + std::to_string(byte);
    if (chunk_byte >= 0) text += " of the chunk at byte " + std::to_string(chunk_byte);
  }
  if (!record.empty()) text += ": " + record;
  return text;
}

BagError::BagError(BagLocation where, const std::string& message)
    : std::runtime_error(where.to_string() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace flisp::rosbag

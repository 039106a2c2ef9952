// Bounds-checked reading of aligned CDR primitives in either byte order
// (internal to flisp_introspection; the decoder turns failures into DecodeErrors).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace flisp::introspection {

class CdrReader {
 public:
  /// Reads from data[origin..size); alignment counts from `origin` (the first
  /// byte after the encapsulation header). Precondition: origin <= size.
  CdrReader(const std::uint8_t* data, std::size_t size, std::size_t origin, bool big_endian)
      : data_(data), size_(size), origin_(origin), pos_(origin), big_endian_(big_endian) {}

  /// Offset of the next byte from the start of the buffer.
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }

  /// Skips padding up to a multiple of `alignment` (1, 2, 4 or 8); false, and
  /// nothing skipped, when the buffer ends first.
  bool align(std::size_t alignment) {
    const std::size_t padding = (alignment - (pos_ - origin_) % alignment) % alignment;
    if (padding > remaining()) return false;
    pos_ += padding;
    return true;
  }

  /// Copies `count` bytes; false, and nothing read, when fewer remain.
  bool read_bytes(void* out, std::size_t count) {
    if (count > remaining()) return false;
    if (count != 0) std::memcpy(out, data_ + pos_, count);
    pos_ += count;
    return true;
  }

  /// An unsigned integer of `size` bytes (1, 2, 4 or 8) in the stream's byte
  /// order, after aligning to `size`; false when the buffer ends first.
  bool read_unsigned(std::size_t size, std::uint64_t& out) {
    if (!align(size) || size > remaining()) return false;
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t shift = 8 * (big_endian_ ? size - 1 - i : i);
      value |= static_cast<std::uint64_t>(data_[pos_ + i]) << shift;
    }
    pos_ += size;
    out = value;
    return true;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t origin_;
  std::size_t pos_;
  bool big_endian_;
};

}  // namespace flisp::introspection

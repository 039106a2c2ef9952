// Little-endian encoding of MCAP's field types (integers, u32-prefixed strings,
// byte arrays and maps) into a buffer, and bounded decoding out of one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/recording/mcap_error.h"

namespace flisp::recording::mcap {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void bytes(const void* data, std::size_t size);
  void string(const std::string& s);  ///< u32 length + bytes
  void string_map(const std::map<std::string, std::string>& map);  ///< u32 byte length + entries
  /// Reserves a u32/u64 length at the current position; patch it later.
  std::size_t reserve_u32() { return reserve(4); }
  std::size_t reserve_u64() { return reserve(8); }
  void patch_u32(std::size_t at, uint32_t v) { patch(at, v, 4); }
  void patch_u64(std::size_t at, uint64_t v) { patch(at, v, 8); }
  std::size_t size() const { return out_.size(); }

 private:
  void put(uint64_t v, int n);
  std::size_t reserve(int n);
  void patch(std::size_t at, uint64_t v, int n);
  std::vector<uint8_t>& out_;
};

/// Reads fields of one record's content; any read past its end throws a
/// McapError naming the file, the field's absolute offset, the record and the field.
class ByteCursor {
 public:
  ByteCursor(const uint8_t* data, std::size_t size, const std::string& file, uint64_t file_offset,
             const char* record)
      : data_(data), size_(size), file_(file), base_(file_offset), record_(record) {}
  /// `file` is kept by reference: it must outlive the cursor.
  ByteCursor(const uint8_t*, std::size_t, std::string&&, uint64_t, const char*) = delete;
  uint8_t u8(const char* field);
  uint16_t u16(const char* field) { return static_cast<uint16_t>(get(field, 2)); }
  uint32_t u32(const char* field) { return static_cast<uint32_t>(get(field, 4)); }
  uint64_t u64(const char* field) { return get(field, 8); }
  std::string string(const char* field);
  /// A u32-length byte array; returns its start and size inside the content.
  const uint8_t* bytes32(const char* field, std::size_t& size);
  /// A u64-length byte array.
  const uint8_t* bytes64(const char* field, std::size_t& size);
  std::map<std::string, std::string> string_map(const char* field);
  /// A sub-cursor over a u32 byte-length-prefixed array or map.
  ByteCursor group32(const char* field);
  /// Everything that is left (a Message's data).
  const uint8_t* rest(std::size_t& size);
  bool at_end() const { return pos_ == size_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  uint64_t get(const char* field, int n);
  void need(const char* field, uint64_t n) const;
  const uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& file_;
  uint64_t base_;
  const char* record_;
};

}  // namespace flisp::recording::mcap

#include "components/recording/mcap_bytes.h"

namespace flisp::recording::mcap {

void ByteWriter::bytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const uint8_t*>(data);
  out_.insert(out_.end(), p, p + size);
}

void ByteWriter::string(const std::string& s) {
  u32(static_cast<uint32_t>(s.size()));
  bytes(s.data(), s.size());
}

void ByteWriter::string_map(const std::map<std::string, std::string>& map) {
  const std::size_t length = reserve_u32();
  for (const auto& [key, value] : map) {
    string(key);
    string(value);
  }
  patch_u32(length, static_cast<uint32_t>(out_.size() - length - 4));
}

void ByteWriter::put(uint64_t v, int n) {
  for (int i = 0; i < n; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

std::size_t ByteWriter::reserve(int n) {
  const std::size_t at = out_.size();
  out_.resize(at + static_cast<std::size_t>(n));
  return at;
}

void ByteWriter::patch(std::size_t at, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}

void ByteCursor::fail(const std::string& message) const {
  throw McapError(file_, base_ + pos_, record_, message);
}

void ByteCursor::need(const char* field, uint64_t n) const {
  if (n > size_ - pos_) {
    fail(std::string("field '") + field + "' needs " + std::to_string(n) + " bytes but the record has " +
         std::to_string(size_ - pos_) + " left");
  }
}

uint64_t ByteCursor::get(const char* field, int n) {
  need(field, static_cast<uint64_t>(n));
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(data_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += static_cast<std::size_t>(n);
  return v;
}

uint8_t ByteCursor::u8(const char* field) { return static_cast<uint8_t>(get(field, 1)); }

std::string ByteCursor::string(const char* field) {
  std::size_t size = 0;
  const uint8_t* p = bytes32(field, size);
  return std::string(reinterpret_cast<const char*>(p), size);
}

const uint8_t* ByteCursor::bytes32(const char* field, std::size_t& size) {
  const std::size_t start = pos_;
  const uint64_t length = get(field, 4);
  if (length > size_ - pos_) {
    pos_ = start;  // errors point at the field, not past its length
    need(field, length + 4);
  }
  const uint8_t* p = data_ + pos_;
  pos_ += static_cast<std::size_t>(length);
  size = static_cast<std::size_t>(length);
  return p;
}

const uint8_t* ByteCursor::bytes64(const char* field, std::size_t& size) {
  const std::size_t start = pos_;
  const uint64_t length = get(field, 8);
  if (length > size_ - pos_) {
    pos_ = start;  // errors point at the field, not past its length
    need(field, length + 8);
  }
  const uint8_t* p = data_ + pos_;
  pos_ += static_cast<std::size_t>(length);
  size = static_cast<std::size_t>(length);
  return p;
}

std::map<std::string, std::string> ByteCursor::string_map(const char* field) {
  ByteCursor entries = group32(field);
  std::map<std::string, std::string> map;
  while (!entries.at_end()) {
    std::string key = entries.string(field);
    map[key] = entries.string(field);
  }
  return map;
}

ByteCursor ByteCursor::group32(const char* field) {
  const std::size_t start = pos_ + 4;
  std::size_t size = 0;
  const uint8_t* p = bytes32(field, size);
  return ByteCursor(p, size, file_, base_ + start, record_);
}

const uint8_t* ByteCursor::rest(std::size_t& size) {
  size = size_ - pos_;
  const uint8_t* p = data_ + pos_;
  pos_ = size_;
  return p;
}

}  // namespace flisp::recording::mcap

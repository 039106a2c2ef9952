#include "components/rosbag/bag_record.h"

#include <cstdio>

namespace flisp::rosbag {

namespace {
// A record header is a handful of short fields (the largest, a connection
// record's, is ~100 bytes); a larger length is corruption, not a header to read.
constexpr uint32_t kMaxHeaderBytes = 1 << 20;
}  // namespace

uint32_t load_u32(const uint8_t* bytes) {
  return static_cast<uint32_t>(bytes[0]) | static_cast<uint32_t>(bytes[1]) << 8 |
         static_cast<uint32_t>(bytes[2]) << 16 | static_cast<uint32_t>(bytes[3]) << 24;
}

uint64_t load_u64(const uint8_t* bytes) {
  return static_cast<uint64_t>(load_u32(bytes)) | static_cast<uint64_t>(load_u32(bytes + 4)) << 32;
}

int64_t load_time_ns(const uint8_t* bytes) {
  return static_cast<int64_t>(load_u32(bytes)) * 1'000'000'000 + load_u32(bytes + 4);
}

std::string op_name(uint8_t op) {
  switch (op) {
    case kOpMessageData: return "message data record";
    case kOpBagHeader: return "bag header record";
    case kOpIndexData: return "index data record";
    case kOpChunk: return "chunk record";
    case kOpChunkInfo: return "chunk info record";
    case kOpConnection: return "connection record";
    default: {
      char text[48];
      std::snprintf(text, sizeof text, "record with unknown op 0x%02x", op);
      return text;
    }
  }
}

const std::string* RecordFields::find(const std::string& name) const {
  for (const auto& field : fields_) {
    if (field.first == name) return &field.second;
  }
  return nullptr;
}

const std::string& RecordFields::bytes(const std::string& name) const {
  const std::string* value = find(name);
  if (value == nullptr) fail("field '" + name + "' is missing");
  return *value;
}

std::string RecordFields::text(const std::string& name, bool optional) const {
  if (optional && !has(name)) return "";
  return bytes(name);
}

const std::string& RecordFields::sized(const std::string& name, std::size_t size) const {
  const std::string& value = bytes(name);
  if (value.size() != size) {
    fail("field '" + name + "' has " + std::to_string(value.size()) + " bytes, expected " +
         std::to_string(size));
  }
  return value;
}

uint8_t RecordFields::u8(const std::string& name) const {
  return static_cast<uint8_t>(sized(name, 1)[0]);
}

uint32_t RecordFields::u32(const std::string& name) const {
  return load_u32(reinterpret_cast<const uint8_t*>(sized(name, 4).data()));
}

uint64_t RecordFields::u64(const std::string& name) const {
  return load_u64(reinterpret_cast<const uint8_t*>(sized(name, 8).data()));
}

int64_t RecordFields::time_ns(const std::string& name) const {
  return load_time_ns(reinterpret_cast<const uint8_t*>(sized(name, 8).data()));
}

RecordFields parse_fields(const uint8_t* data, std::size_t size, BagLocation where) {
  std::vector<std::pair<std::string, std::string>> fields;
  std::size_t pos = 0;
  while (pos < size) {
    if (size - pos < 4) {
      throw BagError(where, "header field at byte " + std::to_string(pos) + " of " +
                                std::to_string(size) + " is cut short (no room for its length)");
    }
    const uint32_t length = load_u32(data + pos);
    pos += 4;
    if (length > size - pos) {
      throw BagError(where, "header field at byte " + std::to_string(pos - 4) + " claims " +
                                std::to_string(length) + " bytes, only " +
                                std::to_string(size - pos) + " remain in the header");
    }
    const std::string field(reinterpret_cast<const char*>(data + pos), length);
    pos += length;
    const auto equals = field.find('=');
    if (equals == std::string::npos) {
      throw BagError(where, "header field at byte " + std::to_string(pos - length - 4) +
                                " has no '=' between name and value");
    }
    std::string name = field.substr(0, equals);
    for (const auto& existing : fields) {
      if (existing.first == name) throw BagError(where, "header field '" + name + "' appears twice");
    }
    fields.emplace_back(std::move(name), field.substr(equals + 1));
  }
  return RecordFields(std::move(where), std::move(fields));
}

BagRecord read_record(const BagInput& input, uint64_t offset, BagLocation where) {
  where.byte = static_cast<int64_t>(offset);
  if (where.record.empty()) where.record = "record";
  const uint64_t size = input.size();
  auto remaining = [&](uint64_t at) { return at <= size ? size - at : 0; };
  if (remaining(offset) < 4) {
    throw BagError(where, "truncated: " + std::to_string(remaining(offset)) +
                              " bytes left, a record needs at least 8");
  }
  uint8_t length_bytes[4];
  input.read(offset, length_bytes, 4);
  const uint32_t header_size = load_u32(length_bytes);
  if (header_size > kMaxHeaderBytes || header_size > remaining(offset + 4)) {
    throw BagError(where, "header length " + std::to_string(header_size) + " is past the end (" +
                              std::to_string(remaining(offset + 4)) + " bytes left)" +
                              (header_size > kMaxHeaderBytes ? " or implausible" : ""));
  }
  std::vector<uint8_t> header(header_size);
  input.read(offset + 4, header.data(), header_size);
  RecordFields fields = parse_fields(header.data(), header.size(), where);
  const uint8_t op = fields.u8("op");
  where.record = op_name(op);
  fields.set_record(where.record);
  const uint64_t data_length_at = offset + 4 + header_size;
  if (remaining(data_length_at) < 4) {
    throw BagError(where, "truncated after its header: no room for the data length");
  }
  input.read(data_length_at, length_bytes, 4);
  const uint32_t data_size = load_u32(length_bytes);
  if (data_size > remaining(data_length_at + 4)) {
    throw BagError(where, "truncated or bad data length: " + std::to_string(data_size) +
                              " bytes of data, " + std::to_string(remaining(data_length_at + 4)) +
                              " left");
  }
  return BagRecord{std::move(fields), op, data_length_at + 4, data_size,
                   data_length_at + 4 + data_size};
}

std::vector<uint8_t> read_record_data(const BagInput& input, const BagRecord& record) {
  std::vector<uint8_t> data(record.data_size);
  input.read(record.data_offset, data.data(), data.size());
  return data;
}

}  // namespace flisp::rosbag

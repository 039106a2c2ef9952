// One record of a ROS bag 2.0 (formats.md): u32 header length, header fields
// (u32 length + "name=value", values binary), u32 data length, data. The same
// field encoding is used by a connection record's data (its connection header).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_input.h"

namespace flisp::rosbag {

/// Record op codes.
enum BagOp : uint8_t {
  kOpMessageData = 0x02,
  kOpBagHeader = 0x03,
  kOpIndexData = 0x04,
  kOpChunk = 0x05,
  kOpChunkInfo = 0x06,
  kOpConnection = 0x07,
};

/// "chunk record" for kOpChunk, ...; "record with unknown op 0x09" otherwise.
std::string op_name(uint8_t op);

/// Header fields with typed access; every failure is a BagError at where().
class RecordFields {
 public:
  RecordFields(BagLocation where, std::vector<std::pair<std::string, std::string>> fields)
      : where_(std::move(where)), fields_(std::move(fields)) {}

  const BagLocation& where() const { return where_; }
  /// Names the record in errors, once its op is known.
  void set_record(const std::string& record) { where_.record = record; }
  bool has(const std::string& name) const { return find(name) != nullptr; }
  /// The field's bytes; throws when it is missing.
  const std::string& bytes(const std::string& name) const;
  /// The field as a string; "" when missing and `optional`.
  std::string text(const std::string& name, bool optional = false) const;
  uint8_t u8(const std::string& name) const;
  uint32_t u32(const std::string& name) const;
  uint64_t u64(const std::string& name) const;
  /// A ROS time (u32 sec, u32 nsec) in nanoseconds.
  int64_t time_ns(const std::string& name) const;
  [[noreturn]] void fail(const std::string& message) const { throw BagError(where_, message); }

 private:
  const std::string* find(const std::string& name) const;
  const std::string& sized(const std::string& name, std::size_t size) const;

  BagLocation where_;
  std::vector<std::pair<std::string, std::string>> fields_;
};

/// Parses `size` bytes of "u32 length + name=value" fields.
RecordFields parse_fields(const uint8_t* data, std::size_t size, BagLocation where);

/// A record's header and where its data lies (data not read).
struct BagRecord {
  RecordFields fields;
  uint8_t op = 0;
  uint64_t data_offset = 0;  ///< in the same input as the record
  uint32_t data_size = 0;
  uint64_t end = 0;          ///< offset just past the record
};

/// Reads the record at `offset` of `input`. `where` names the file, and the
/// chunk when `input` is a chunk's uncompressed data; its byte is set here.
/// Throws BagError when the record does not fit in the input or its op is missing.
BagRecord read_record(const BagInput& input, uint64_t offset, BagLocation where);

/// The data of `record`.
std::vector<uint8_t> read_record_data(const BagInput& input, const BagRecord& record);

/// Little-endian u32 / u64 from bytes.
uint32_t load_u32(const uint8_t* bytes);
uint64_t load_u64(const uint8_t* bytes);
/// u32 sec, u32 nsec at `bytes` in nanoseconds.
int64_t load_time_ns(const uint8_t* bytes);

}  // namespace flisp::rosbag

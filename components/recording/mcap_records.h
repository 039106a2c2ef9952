// MCAP's records as structs, each with its encoding (a whole record: opcode,
// length, content) and its decoding (from a record's content).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/recording/mcap_bytes.h"

namespace flisp::recording::mcap {

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;  ///< "omgidl" for ours
  std::string data;      ///< the IDL text for ours
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  ///< "cdr" for ours
  std::map<std::string, std::string> metadata;
};

/// A Message record without its data (which follows the header in the record).
struct MessageHeader {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
};
inline constexpr std::size_t kMessageHeaderSize = 2 + 4 + 8 + 8;

/// A Chunk record's fields before its records.
struct ChunkHeader {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;  ///< "", "zstd" or "lz4"
  uint64_t records_size = 0;
};

struct MessageIndexEntry {
  uint64_t log_time = 0;
  uint64_t offset = 0;  ///< of the Message record inside the uncompressed chunk records
};

struct MessageIndex {
  uint16_t channel_id = 0;
  std::vector<MessageIndexEntry> records;
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;  ///< the whole Chunk record, opcode and length included
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

// Each appends a whole record to `out`.
void encode(const Header& r, std::vector<uint8_t>& out);
void encode(const Schema& r, std::vector<uint8_t>& out);
void encode(const Channel& r, std::vector<uint8_t>& out);
void encode_message(const MessageHeader& r, const uint8_t* data, std::size_t size,
                    std::vector<uint8_t>& out);
/// The Chunk record's prefix and fields up to and including the records' u64 length.
void encode_chunk_prefix(const ChunkHeader& r, std::vector<uint8_t>& out);
void encode(const MessageIndex& r, std::vector<uint8_t>& out);
void encode(const ChunkIndex& r, std::vector<uint8_t>& out);
void encode(const Statistics& r, std::vector<uint8_t>& out);
void encode(const Metadata& r, std::vector<uint8_t>& out);
void encode(const MetadataIndex& r, std::vector<uint8_t>& out);
void encode(const SummaryOffset& r, std::vector<uint8_t>& out);
void encode_data_end(uint32_t data_section_crc, std::vector<uint8_t>& out);
/// The Footer without its summary_crc (which covers these bytes too).
void encode_footer_without_crc(const Footer& r, std::vector<uint8_t>& out);

// Each decodes one record's content; throws McapError on malformed fields.
Header decode_header(ByteCursor& in);
Schema decode_schema(ByteCursor& in);
Channel decode_channel(ByteCursor& in);
MessageHeader decode_message_header(ByteCursor& in);
/// Leaves `in` at the start of the chunk's records.
ChunkHeader decode_chunk_header(ByteCursor& in);
MessageIndex decode_message_index(ByteCursor& in);
ChunkIndex decode_chunk_index(ByteCursor& in);
Statistics decode_statistics(ByteCursor& in);
Metadata decode_metadata(ByteCursor& in);
MetadataIndex decode_metadata_index(ByteCursor& in);
SummaryOffset decode_summary_offset(ByteCursor& in);
Footer decode_footer(ByteCursor& in);

}  // namespace flisp::recording::mcap

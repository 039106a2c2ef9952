#include "components/recording/mcap_records.h"

#include "components/recording/mcap_format.h"

namespace flisp::recording::mcap {

namespace {

// Writes the opcode and a length patched when the content is done.
class Record {
 public:
  Record(Op op, std::vector<uint8_t>& out) : w(out) {
    w.u8(static_cast<uint8_t>(op));
    length_at_ = w.reserve_u64();
  }
  ~Record() { w.patch_u64(length_at_, w.size() - length_at_ - 8); }
  ByteWriter w;

 private:
  std::size_t length_at_;
};

template <typename K>
void put_u64_map(ByteWriter& w, const std::map<K, uint64_t>& map) {
  const std::size_t at = w.reserve_u32();
  for (const auto& [key, value] : map) {
    w.u16(key);
    w.u64(value);
  }
  w.patch_u32(at, static_cast<uint32_t>(w.size() - at - 4));
}

std::map<uint16_t, uint64_t> get_u64_map(ByteCursor& in, const char* field) {
  ByteCursor entries = in.group32(field);
  std::map<uint16_t, uint64_t> map;
  while (!entries.at_end()) {
    const uint16_t key = entries.u16(field);
    map[key] = entries.u64(field);
  }
  return map;
}

}  // namespace

void encode(const Header& r, std::vector<uint8_t>& out) {
  Record rec(Op::kHeader, out);
  rec.w.string(r.profile);
  rec.w.string(r.library);
}

void encode(const Schema& r, std::vector<uint8_t>& out) {
  Record rec(Op::kSchema, out);
  rec.w.u16(r.id);
  rec.w.string(r.name);
  rec.w.string(r.encoding);
  rec.w.string(r.data);
}

void encode(const Channel& r, std::vector<uint8_t>& out) {
  Record rec(Op::kChannel, out);
  rec.w.u16(r.id);
  rec.w.u16(r.schema_id);
  rec.w.string(r.topic);
  rec.w.string(r.message_encoding);
  rec.w.string_map(r.metadata);
}

void encode_message(const MessageHeader& r, const uint8_t* data, std::size_t size,
                    std::vector<uint8_t>& out) {
  Record rec(Op::kMessage, out);
  rec.w.u16(r.channel_id);
  rec.w.u32(r.sequence);
  rec.w.u64(r.log_time);
  rec.w.u64(r.publish_time);
  rec.w.bytes(data, size);
}

void encode_chunk_prefix(const ChunkHeader& r, std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.u8(static_cast<uint8_t>(Op::kChunk));
  w.u64(8 + 8 + 8 + 4 + 4 + r.compression.size() + 8 + r.records_size);
  w.u64(r.message_start_time);
  w.u64(r.message_end_time);
  w.u64(r.uncompressed_size);
  w.u32(r.uncompressed_crc);
  w.string(r.compression);
  w.u64(r.records_size);
}

void encode(const MessageIndex& r, std::vector<uint8_t>& out) {
  Record rec(Op::kMessageIndex, out);
  rec.w.u16(r.channel_id);
  rec.w.u32(static_cast<uint32_t>(r.records.size() * 16));
  for (const MessageIndexEntry& e : r.records) {
    rec.w.u64(e.log_time);
    rec.w.u64(e.offset);
  }
}

void encode(const ChunkIndex& r, std::vector<uint8_t>& out) {
  Record rec(Op::kChunkIndex, out);
  rec.w.u64(r.message_start_time);
  rec.w.u64(r.message_end_time);
  rec.w.u64(r.chunk_start_offset);
  rec.w.u64(r.chunk_length);
  put_u64_map(rec.w, r.message_index_offsets);
  rec.w.u64(r.message_index_length);
  rec.w.string(r.compression);
  rec.w.u64(r.compressed_size);
  rec.w.u64(r.uncompressed_size);
}

void encode(const Statistics& r, std::vector<uint8_t>& out) {
  Record rec(Op::kStatistics, out);
  rec.w.u64(r.message_count);
  rec.w.u16(r.schema_count);
  rec.w.u32(r.channel_count);
  rec.w.u32(r.attachment_count);
  rec.w.u32(r.metadata_count);
  rec.w.u32(r.chunk_count);
  rec.w.u64(r.message_start_time);
  rec.w.u64(r.message_end_time);
  put_u64_map(rec.w, r.channel_message_counts);
}

void encode(const Metadata& r, std::vector<uint8_t>& out) {
  Record rec(Op::kMetadata, out);
  rec.w.string(r.name);
  rec.w.string_map(r.metadata);
}

void encode(const MetadataIndex& r, std::vector<uint8_t>& out) {
  Record rec(Op::kMetadataIndex, out);
  rec.w.u64(r.offset);
  rec.w.u64(r.length);
  rec.w.string(r.name);
}

void encode(const SummaryOffset& r, std::vector<uint8_t>& out) {
  Record rec(Op::kSummaryOffset, out);
  rec.w.u8(r.group_opcode);
  rec.w.u64(r.group_start);
  rec.w.u64(r.group_length);
}

void encode_data_end(uint32_t data_section_crc, std::vector<uint8_t>& out) {
  Record rec(Op::kDataEnd, out);
  rec.w.u32(data_section_crc);
}

void encode_footer_without_crc(const Footer& r, std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.u8(static_cast<uint8_t>(Op::kFooter));
  w.u64(kFooterContentSize);
  w.u64(r.summary_start);
  w.u64(r.summary_offset_start);
}

Header decode_header(ByteCursor& in) {
  Header r;
  r.profile = in.string("profile");
  r.library = in.string("library");
  return r;
}

Schema decode_schema(ByteCursor& in) {
  Schema r;
  r.id = in.u16("id");
  if (r.id == 0) in.fail("schema id 0 is reserved (it means 'no schema')");
  r.name = in.string("name");
  r.encoding = in.string("encoding");
  r.data = in.string("data");
  return r;
}

Channel decode_channel(ByteCursor& in) {
  Channel r;
  r.id = in.u16("id");
  r.schema_id = in.u16("schema_id");
  r.topic = in.string("topic");
  r.message_encoding = in.string("message_encoding");
  r.metadata = in.string_map("metadata");
  return r;
}

MessageHeader decode_message_header(ByteCursor& in) {
  MessageHeader r;
  r.channel_id = in.u16("channel_id");
  r.sequence = in.u32("sequence");
  r.log_time = in.u64("log_time");
  r.publish_time = in.u64("publish_time");
  return r;
}

ChunkHeader decode_chunk_header(ByteCursor& in) {
  ChunkHeader r;
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.uncompressed_size = in.u64("uncompressed_size");
  r.uncompressed_crc = in.u32("uncompressed_crc");
  r.compression = in.string("compression");
  r.records_size = in.u64("records");
  return r;
}

MessageIndex decode_message_index(ByteCursor& in) {
  MessageIndex r;
  r.channel_id = in.u16("channel_id");
  ByteCursor entries = in.group32("records");
  while (!entries.at_end()) {
    MessageIndexEntry e;
    e.log_time = entries.u64("records.log_time");
    e.offset = entries.u64("records.offset");
    r.records.push_back(e);
  }
  return r;
}

ChunkIndex decode_chunk_index(ByteCursor& in) {
  ChunkIndex r;
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.chunk_start_offset = in.u64("chunk_start_offset");
  r.chunk_length = in.u64("chunk_length");
  r.message_index_offsets = get_u64_map(in, "message_index_offsets");
  r.message_index_length = in.u64("message_index_length");
  r.compression = in.string("compression");
  r.compressed_size = in.u64("compressed_size");
  r.uncompressed_size = in.u64("uncompressed_size");
  return r;
}

Statistics decode_statistics(ByteCursor& in) {
  Statistics r;
  r.message_count = in.u64("message_count");
  r.schema_count = in.u16("schema_count");
  r.channel_count = in.u32("channel_count");
  r.attachment_count = in.u32("attachment_count");
  r.metadata_count = in.u32("metadata_count");
  r.chunk_count = in.u32("chunk_count");
  r.message_start_time = in.u64("message_start_time");
  r.message_end_time = in.u64("message_end_time");
  r.channel_message_counts = get_u64_map(in, "channel_message_counts");
  return r;
}

Metadata decode_metadata(ByteCursor& in) {
  Metadata r;
  r.name = in.string("name");
  r.metadata = in.string_map("metadata");
  return r;
}

MetadataIndex decode_metadata_index(ByteCursor& in) {
  MetadataIndex r;
  r.offset = in.u64("offset");
  r.length = in.u64("length");
  r.name = in.string("name");
  return r;
}

SummaryOffset decode_summary_offset(ByteCursor& in) {
  SummaryOffset r;
  r.group_opcode = in.u8("group_opcode");
  r.group_start = in.u64("group_start");
  r.group_length = in.u64("group_length");
  return r;
}

Footer decode_footer(ByteCursor& in) {
  Footer r;
  r.summary_start = in.u64("summary_start");
  r.summary_offset_start = in.u64("summary_offset_start");
  r.summary_crc = in.u32("summary_crc");
  return r;
}

}  // namespace flisp::recording::mcap

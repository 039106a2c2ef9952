#include "components/recording/mcap_info.h"

#include <cstring>
#include <fstream>

#include "components/recording/mcap_format.h"
#include "components/recording/mcap_reader.h"

namespace flisp::recording {

namespace {

using namespace mcap;

std::string compression_label(const std::string& name) { return name.empty() ? "none" : name; }

void add_topics(const std::map<uint16_t, Schema>& schemas, const std::map<uint16_t, Channel>& channels,
                const std::map<uint16_t, uint64_t>& counts, RecordingInfo& info) {
  for (const auto& [id, channel] : channels) {
    RecordingTopicInfo t;
    t.topic = channel.topic;
    const auto schema = schemas.find(channel.schema_id);
    t.type = schema != schemas.end() ? schema->second.name : "(no schema)";
    t.message_encoding = channel.message_encoding;
    const auto count = counts.find(id);
    t.message_count = count == counts.end() ? 0 : count->second;
    info.topics.push_back(std::move(t));
  }
}

// Everything from the records themselves: what `info` falls back to, and what `verify` checks.
struct Scan {
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::map<uint16_t, uint64_t> counts;
  RecordingInfo partial;  // times, counts, chunks, metadata
  ScanEnd end;
};

Scan scan_records(McapReader& reader) {
  Scan s;
  RecordingInfo& info = s.partial;
  bool any = false;
  auto message = [&](ByteCursor& in) {
    const MessageHeader h = decode_message_header(in);
    const auto t = static_cast<int64_t>(h.log_time);
    info.start_time_ns = any ? std::min(info.start_time_ns, t) : t;
    info.end_time_ns = any ? std::max(info.end_time_ns, t) : t;
    any = true;
    ++info.message_count;
    ++s.counts[h.channel_id];
  };
  s.end = reader.scan(
      [&](const RecordView& r) {
        ByteCursor in(r.content->data(), r.content->size(), reader.path(), r.offset + kRecordPrefixSize,
                      op_name(r.opcode));
        switch (static_cast<Op>(r.opcode)) {
          case Op::kSchema: { Schema x = decode_schema(in); s.schemas[x.id] = x; break; }
          case Op::kChannel: { Channel x = decode_channel(in); s.channels[x.id] = x; break; }
          case Op::kMessage: message(in); break;
          case Op::kMetadata: {
            Metadata m = decode_metadata(in);
            info.metadata.emplace_back(m.name, m.metadata);
            break;
          }
          case Op::kChunk: {
            ChunkHeader header;
            const std::vector<uint8_t> records = reader.chunk_records(*r.content, r.offset, &header);
            ++info.chunk_count;
            ++info.chunks_by_compression[compression_label(header.compression)];
            info.compressed_bytes += header.records_size;
            info.uncompressed_bytes += header.uncompressed_size;
            reader.for_each_chunk_record(records, r.offset, [&](uint8_t op, uint64_t, ByteCursor& rec) {
              if (op == static_cast<uint8_t>(Op::kSchema)) { Schema x = decode_schema(rec); s.schemas[x.id] = x; }
              if (op == static_cast<uint8_t>(Op::kChannel)) { Channel x = decode_channel(rec); s.channels[x.id] = x; }
              if (op == static_cast<uint8_t>(Op::kMessage)) message(rec);
            });
            break;
          }
          default: break;
        }
      },
      !reader.has_summary());  // a file without a footer is expected to be cut off
  return s;
}

}  // namespace

bool is_mcap_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[kMagicSize] = {};
  return in.read(magic, kMagicSize) && std::memcmp(magic, kMagic, kMagicSize) == 0;
}

RecordingInfo read_mcap_info(const std::string& path, bool verify) {
  McapReader reader(path);
  RecordingInfo info;
  if (reader.has_summary() && reader.summary().has_statistics && !verify) {
    const McapSummary& summary = reader.summary();
    const Statistics& stats = summary.statistics;
    info.start_time_ns = static_cast<int64_t>(stats.message_start_time);
    info.end_time_ns = static_cast<int64_t>(stats.message_end_time);
    info.message_count = stats.message_count;
    info.chunk_count = stats.chunk_count;
    for (const ChunkIndex& c : summary.chunk_indexes) {
      ++info.chunks_by_compression[compression_label(c.compression)];
      info.compressed_bytes += c.compressed_size;
      info.uncompressed_bytes += c.uncompressed_size;
    }
    add_topics(summary.schemas, summary.channels, stats.channel_message_counts, info);
    for (const MetadataIndex& m : summary.metadata_indexes) {
      const std::vector<uint8_t> content = reader.read_record(m.offset, Op::kMetadata);
      ByteCursor in(content.data(), content.size(), path, m.offset + kRecordPrefixSize, "Metadata");
      Metadata metadata = decode_metadata(in);
      info.metadata.emplace_back(metadata.name, metadata.metadata);
    }
    info.notes.push_back("figures from the summary (--verify reads and checks every record)");
  } else {
    Scan s = scan_records(reader);
    const std::vector<std::string> notes = info.notes;
    info = s.partial;
    add_topics(s.schemas, s.channels, s.counts, info);
    if (!reader.has_summary()) {
      info.notes.push_back("no summary (" + reader.missing_summary_reason() + "): figures from a scan of the records");
    } else if (!reader.summary().has_statistics) {
      info.notes.push_back("the summary has no Statistics: figures from a scan of the records");
    } else {
      info.notes.push_back("verified: every record read, chunk CRCs and the DataEnd CRC checked");
    }
    if (!s.end.data_end) {
      info.notes.push_back("the data section is cut off " + s.end.truncation + "; 'flisp record --recover " + path +
                           "' keeps the complete chunks and rebuilds the summary");
    }
  }
  info.path = path;
  info.format = "MCAP";
  info.writer = reader.header().library;
  info.file_size = reader.file_size();
  return info;
}

}  // namespace flisp::recording

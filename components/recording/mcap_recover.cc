#include "components/recording/mcap_recover.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "components/recording/mcap_compression.h"
#include "components/recording/mcap_format.h"
#include "components/recording/mcap_reader.h"
#include "components/recording/mcap_writer.h"

namespace flisp::recording::mcap {

namespace {

// Counts the complete Message records at the start of a cut-off chunk.
uint64_t count_messages_in_prefix(const std::vector<uint8_t>& partial_content, const std::string& file,
                                  uint64_t offset) {
  ByteCursor in(partial_content.data(), partial_content.size(), file, offset, "Chunk");
  ChunkHeader header;
  try {
    header = decode_chunk_header(in);
  } catch (const McapError&) {
    return 0;  // cut inside the chunk's own fields
  }
  std::size_t size = 0;
  const uint8_t* data = in.rest(size);
  std::vector<uint8_t> records;
  try {
    records = decompress_prefix(header.compression, data, size, header.uncompressed_size);
  } catch (const std::runtime_error&) {
    return 0;
  }
  uint64_t count = 0;
  std::size_t pos = 0;
  while (records.size() - pos >= kRecordPrefixSize) {
    uint64_t length = 0;
    for (int i = 8; i >= 1; --i) length = (length << 8) | records[pos + static_cast<std::size_t>(i)];
    if (length > records.size() - pos - kRecordPrefixSize) break;
    if (records[pos] == static_cast<uint8_t>(Op::kMessage)) ++count;
    pos += kRecordPrefixSize + static_cast<std::size_t>(length);
  }
  return count;
}

class Rebuilder {
 public:
  Rebuilder(McapReader& reader, const std::string& output, RecoverReport& report)
      : reader_(reader), report_(report), output_(output) {}

  void record(const RecordView& r) {
    const std::vector<uint8_t>& content = *r.content;
    ByteCursor in(content.data(), content.size(), reader_.path(), r.offset + kRecordPrefixSize, op_name(r.opcode));
    switch (static_cast<Op>(r.opcode)) {
      case Op::kSchema: schema(decode_schema(in)); break;
      case Op::kChannel: channel(decode_channel(in)); break;
      case Op::kMessage: message(in); break;
      case Op::kChunk: chunk(r); break;
      case Op::kMetadata: {
        const Metadata m = decode_metadata(in);
        writer().add_metadata(m.name, m.metadata);
        ++report_.metadata_kept;
        break;
      }
      default: break;  // indexes are rebuilt; attachments and private records are not kept
    }
  }

  McapWriter& writer() {
    if (!writer_) {
      McapWriterOptions options;
      options.compression = compression_;
      options.chunk_size = UINT64_MAX;  // chunks end where the input's ended
      options.profile = reader_.header().profile;
      options.library = reader_.header().library;
      writer_ = std::make_unique<McapWriter>(output_, options);
    }
    return *writer_;
  }

 private:
  void schema(const Schema& s) {
    if (schema_ids_.count(s.id)) return;
    schema_ids_[s.id] = writer().add_schema(s.name, s.encoding, s.data);
  }
  void channel(const Channel& c) {
    if (channel_ids_.count(c.id)) return;
    const auto schema = schema_ids_.find(c.schema_id);
    if (c.schema_id != 0 && schema == schema_ids_.end()) {
      throw std::runtime_error("channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) +
                               " which no earlier record defines");
    }
    channel_ids_[c.id] = writer().add_channel(c.schema_id == 0 ? 0 : schema->second, c.topic, c.message_encoding,
                                              c.metadata);
  }
  void message(ByteCursor& in) {
    const MessageHeader h = decode_message_header(in);
    const auto channel = channel_ids_.find(h.channel_id);
    if (channel == channel_ids_.end()) {
      throw std::runtime_error("a message on channel " + std::to_string(h.channel_id) +
                               " which no earlier record defines");
    }
    std::size_t size = 0;
    const uint8_t* data = in.rest(size);
    writer().write_message(channel->second, h.sequence, h.log_time, h.publish_time, data, size);
    ++report_.messages_kept;
  }
  void chunk(const RecordView& r) {
    ChunkHeader header;
    const std::vector<uint8_t> records = reader_.chunk_records(*r.content, r.offset, &header);
    if (!writer_) compression_ = header.compression == "zstd" ? Compression::kZstd
                                 : header.compression == "lz4" ? Compression::kLz4
                                                               : Compression::kNone;
    reader_.for_each_chunk_record(records, r.offset, [&](uint8_t op, uint64_t, ByteCursor& in) {
      if (op == static_cast<uint8_t>(Op::kSchema)) schema(decode_schema(in));
      if (op == static_cast<uint8_t>(Op::kChannel)) channel(decode_channel(in));
      if (op == static_cast<uint8_t>(Op::kMessage)) message(in);
    });
    writer().end_chunk();
    ++report_.chunks_kept;
  }

  McapReader& reader_;
  RecoverReport& report_;
  std::string output_;
  Compression compression_ = Compression::kZstd;
  std::unique_ptr<McapWriter> writer_;
  std::map<uint16_t, uint16_t> schema_ids_;
  std::map<uint16_t, uint16_t> channel_ids_;
};

// Thrown by the visitor to end the scan at a record that fails its checks.
struct StopHere {
  uint64_t offset;
  std::string why;
};

}  // namespace

RecoverReport recover_mcap(const std::string& input, const std::string& output) {
  McapReader reader(input, McapReader::Summary::kIgnore);  // it may be missing or damaged
  RecoverReport report;
  const std::string target = output == input ? input + ".recover.tmp" : output;
  Rebuilder rebuilder(reader, target, report);
  uint64_t good_end = 0;
  try {
    const ScanEnd end = reader.scan(
        [&](const RecordView& r) {
          try {
            rebuilder.record(r);
          } catch (const std::runtime_error& error) {
            throw StopHere{r.offset, error.what()};
          }
          good_end = r.offset + kRecordPrefixSize + r.content->size();
        },
        true);
    report.had_data_end = end.data_end;
    if (end.data_end) {
      good_end = reader.file_size();
    } else {
      good_end = end.offset;
      report.stopped_because = end.truncation;
      // A cut-off Chunk: count what its readable start held.
      const std::vector<uint8_t> prefix = reader.read_at(end.offset, std::min<uint64_t>(kRecordPrefixSize, reader.file_size() - end.offset), "record");
      if (!prefix.empty() && prefix[0] == static_cast<uint8_t>(Op::kChunk) && prefix.size() == kRecordPrefixSize) {
        report.dropped_a_chunk = true;
        const std::vector<uint8_t> partial =
            reader.read_at(end.offset + kRecordPrefixSize, reader.file_size() - end.offset - kRecordPrefixSize, "Chunk");
        report.messages_lost_at_least = count_messages_in_prefix(partial, input, end.offset + kRecordPrefixSize);
      }
    }
  } catch (const StopHere& stop) {
    good_end = stop.offset;
    report.stopped_because = "at offset " + std::to_string(stop.offset) + ": " + stop.why;
    report.dropped_a_chunk = true;
  } catch (const McapError& error) {
    // A record that fails the scan's own checks (bad opcode, bad DataEnd CRC):
    // keep what came before it.
    good_end = error.offset();
    report.stopped_because = error.what();
  }
  report.bytes_dropped = reader.file_size() - std::min(good_end, reader.file_size());
  rebuilder.writer().close();
  if (target != output && std::rename(target.c_str(), output.c_str()) != 0) {
    throw std::runtime_error("cannot replace " + output + " with the rebuilt " + target);
  }
  return report;
}

}  // namespace flisp::recording::mcap

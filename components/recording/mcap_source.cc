#include "components/recording/mcap_source.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "components/recording/mcap_format.h"
#include "components/recording/mcap_reader.h"

namespace flisp::recording {

namespace {

using mcap::McapError;

// Where one message is: its chunk (by index into the summary's chunk indexes)
// and its offset in that chunk's uncompressed records.
struct Entry {
  int64_t log_time;
  uint32_t chunk;
  uint64_t offset;
};

class McapSource final : public MessageSource {
 public:
  explicit McapSource(const std::string& path) : reader_(path) {
    if (!reader_.has_summary()) {
      throw McapError(path, reader_.file_size(), "",
                      "no summary to index the messages by: " + reader_.missing_summary_reason() +
                          "; 'flisp record --recover " + path + "' rebuilds it");
    }
    const mcap::McapSummary& summary = reader_.summary();
    for (const auto& [id, channel] : summary.channels) {
      if (channel.message_encoding != "cdr") continue;
      RecordedTopic topic;
      topic.topic = channel.topic;
      const auto schema = summary.schemas.find(channel.schema_id);
      const auto type = channel.metadata.find("dds_type_name");
      if (type != channel.metadata.end()) {
        topic.dds_type_name = type->second;
      } else if (schema != summary.schemas.end()) {
        topic.dds_type_name = schema->second.name;
      }
      if (schema != summary.schemas.end() && schema->second.encoding == "omgidl") {
        topic.idl_text = schema->second.data;
      }
      topic_of_channel_[id] = topics_.size();
      topics_.push_back(std::move(topic));
    }
    for (uint32_t c = 0; c < summary.chunk_indexes.size(); ++c) index_chunk(c);
    // Equal log times keep the order they were written in.
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return std::tie(a.log_time, a.chunk, a.offset) < std::tie(b.log_time, b.chunk, b.offset);
    });
  }

  const std::vector<RecordedTopic>& topics() const override { return topics_; }

  bool next(RecordedMessage& message) override {
    while (cursor_ < entries_.size()) {
      const Entry& entry = entries_[cursor_++];
      load_chunk(entry.chunk);
      const uint64_t chunk_offset = reader_.summary().chunk_indexes[entry.chunk].chunk_start_offset;
      const std::string context = reader_.chunk_context(chunk_offset);
      if (entry.offset >= chunk_.size() || chunk_.size() - entry.offset < mcap::kRecordPrefixSize) {
        throw McapError(context, entry.offset, "MessageIndex", "points past the chunk's records");
      }
      if (chunk_[entry.offset] != static_cast<uint8_t>(mcap::Op::kMessage)) {
        throw McapError(context, entry.offset, mcap::op_name(chunk_[entry.offset]),
                        "a MessageIndex points here but this is not a Message record");
      }
      uint64_t length = 0;
      for (int i = 8; i >= 1; --i) length = (length << 8) | chunk_[entry.offset + static_cast<std::size_t>(i)];
      if (length > chunk_.size() - entry.offset - mcap::kRecordPrefixSize) {
        throw McapError(context, entry.offset, "Message", "content length runs past the chunk's records");
      }
      mcap::ByteCursor in(chunk_.data() + entry.offset + mcap::kRecordPrefixSize, static_cast<std::size_t>(length),
                          context, entry.offset + mcap::kRecordPrefixSize, "Message");
      const mcap::MessageHeader header = mcap::decode_message_header(in);
      const auto topic = topic_of_channel_.find(header.channel_id);
      if (topic == topic_of_channel_.end()) {
        if (reader_.summary().channels.count(header.channel_id) == 0) {
          throw McapError(context, entry.offset, "Message",
                          "channel " + std::to_string(header.channel_id) + " is not in the summary");
        }
        continue;  // a channel that is not CDR
      }
      std::size_t size = 0;
      const uint8_t* data = in.rest(size);
      message.topic_index = topic->second;
      message.log_time_ns = static_cast<int64_t>(header.log_time);
      message.publish_time_ns = static_cast<int64_t>(header.publish_time);
      message.data.assign(data, data + size);
      return true;
    }
    return false;
  }

  void seek(int64_t time_ns) override {
    cursor_ = static_cast<std::size_t>(
        std::lower_bound(entries_.begin(), entries_.end(), time_ns,
                         [](const Entry& e, int64_t t) { return e.log_time < t; }) -
        entries_.begin());
  }

  int64_t start_time_ns() const override { return entries_.empty() ? 0 : entries_.front().log_time; }
  int64_t end_time_ns() const override { return entries_.empty() ? 0 : entries_.back().log_time; }

 private:
  // Message positions from the chunk's MessageIndex records (written after the
  // chunk); a chunk without them is decompressed and walked instead.
  void index_chunk(uint32_t c) {
    const mcap::ChunkIndex& chunk = reader_.summary().chunk_indexes[c];
    if (chunk.message_index_offsets.empty()) {
      load_chunk(c);
      reader_.for_each_chunk_record(chunk_, chunk.chunk_start_offset, [&](uint8_t op, uint64_t at, mcap::ByteCursor& in) {
        if (op != static_cast<uint8_t>(mcap::Op::kMessage)) return;
        const mcap::MessageHeader header = mcap::decode_message_header(in);
        if (topic_of_channel_.count(header.channel_id)) add(header.log_time, c, at);
      });
      return;
    }
    for (const auto& [channel_id, offset] : chunk.message_index_offsets) {
      if (topic_of_channel_.count(channel_id) == 0) continue;
      const std::vector<uint8_t> content = reader_.read_record(offset, mcap::Op::kMessageIndex);
      mcap::ByteCursor in(content.data(), content.size(), reader_.path(), offset + mcap::kRecordPrefixSize,
                          "MessageIndex");
      const mcap::MessageIndex index = mcap::decode_message_index(in);
      if (index.channel_id != channel_id) {
        throw McapError(reader_.path(), offset, "MessageIndex",
                        "is for channel " + std::to_string(index.channel_id) + " but the ChunkIndex lists it for " +
                            std::to_string(channel_id));
      }
      for (const mcap::MessageIndexEntry& e : index.records) add(e.log_time, c, e.offset);
    }
  }

  void add(uint64_t log_time, uint32_t chunk, uint64_t offset) {
    if (log_time > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      throw McapError(reader_.path(), reader_.summary().chunk_indexes[chunk].chunk_start_offset, "MessageIndex",
                      "log_time " + std::to_string(log_time) + " is beyond year 2262");
    }
    entries_.push_back({static_cast<int64_t>(log_time), chunk, offset});
  }

  void load_chunk(uint32_t c) {
    if (loaded_chunk_ == static_cast<int64_t>(c)) return;
    const uint64_t offset = reader_.summary().chunk_indexes[c].chunk_start_offset;
    const std::vector<uint8_t> content = reader_.read_record(offset, mcap::Op::kChunk);
    chunk_ = reader_.chunk_records(content, offset);
    loaded_chunk_ = c;
  }

  mcap::McapReader reader_;
  std::vector<RecordedTopic> topics_;
  std::map<uint16_t, std::size_t> topic_of_channel_;
  std::vector<Entry> entries_;
  std::size_t cursor_ = 0;
  std::vector<uint8_t> chunk_;
  int64_t loaded_chunk_ = -1;
};

}  // namespace

std::unique_ptr<MessageSource> open_mcap_source(const std::string& path) {
  return std::make_unique<McapSource>(path);
}

}  // namespace flisp::recording

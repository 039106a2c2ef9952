#include "components/recording/mcap_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "components/recording/mcap_crc.h"
#include "components/recording/mcap_format.h"

namespace flisp::recording::mcap {


McapWriter::McapWriter(const std::string& path, const McapWriterOptions& options)
    : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  }
  std::vector<uint8_t> start(kMagic, kMagic + kMagicSize);
  encode(Header{options.profile, options.library}, start);
  write_out(start);
}

McapWriter::~McapWriter() {
  if (file_ == nullptr) return;
  try {
    close();
  } catch (const std::exception&) {
    // A destructor cannot report it; callers that care call close() themselves.
    if (file_ != nullptr) std::fclose(file_);
  }
}

void McapWriter::write_out(const std::vector<uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(path_ + ": write failed at offset " + std::to_string(offset_) + ": " +
                             std::strerror(errno));
  }
  data_crc_ = crc32_update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  Schema schema{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  std::vector<uint8_t> record;
  encode(schema, record);
  write_out(record);
  schemas_.push_back(std::move(schema));
  return schemas_.back().id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic,
                                 const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (channels_.size() >= 0xFFFF) throw std::runtime_error(path_ + ": more than 65535 channels");
  Channel channel{static_cast<uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  std::vector<uint8_t> record;
  encode(channel, record);
  write_out(record);
  channels_.push_back(std::move(channel));
  return channels_.back().id;
}

void McapWriter::write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                               uint64_t publish_time_ns, const uint8_t* data, std::size_t size) {
  if (channel_id >= channels_.size()) {
    throw std::invalid_argument(path_ + ": message on unknown channel " + std::to_string(channel_id));
  }
  if (chunk_records_.empty()) {
    chunk_start_time_ = log_time_ns;
    chunk_end_time_ = log_time_ns;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  MessageIndex& index = chunk_message_indexes_[channel_id];
  index.channel_id = channel_id;
  index.records.push_back({log_time_ns, chunk_records_.size()});
  encode_message({channel_id, sequence, log_time_ns, publish_time_ns}, data, size, chunk_records_);

  if (statistics_.message_count == 0) {
    statistics_.message_start_time = log_time_ns;
    statistics_.message_end_time = log_time_ns;
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];
  statistics_.message_start_time = std::min(statistics_.message_start_time, log_time_ns);
  statistics_.message_end_time = std::max(statistics_.message_end_time, log_time_ns);
  if (chunk_records_.size() >= options_.chunk_size) end_chunk();
}

void McapWriter::add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata) {
  std::vector<uint8_t> record;
  encode(Metadata{name, metadata}, record);
  metadata_indexes_.push_back({offset_, record.size(), name});
  write_out(record);
  ++statistics_.metadata_count;
}

void McapWriter::end_chunk() {
  if (chunk_records_.empty()) return;
  ChunkHeader header;
  header.message_start_time = chunk_start_time_;
  header.message_end_time = chunk_end_time_;
  header.uncompressed_size = chunk_records_.size();
  header.uncompressed_crc = crc32_update(0, chunk_records_.data(), chunk_records_.size());
  header.compression = compression_name(options_.compression);
  std::vector<uint8_t> compressed;
  compress(options_.compression, chunk_records_.data(), chunk_records_.size(), compressed);
  header.records_size = compressed.size();

  ChunkIndex index;
  index.message_start_time = header.message_start_time;
  index.message_end_time = header.message_end_time;
  index.chunk_start_offset = offset_;
  index.compression = header.compression;
  index.compressed_size = compressed.size();
  index.uncompressed_size = header.uncompressed_size;

  std::vector<uint8_t> record;
  encode_chunk_prefix(header, record);
  write_out(record);
  write_out(compressed);
  index.chunk_length = offset_ - index.chunk_start_offset;

  std::vector<uint8_t> indexes;
  for (const auto& [channel_id, message_index] : chunk_message_indexes_) {
    index.message_index_offsets[channel_id] = offset_ + indexes.size();
    encode(message_index, indexes);
  }
  write_out(indexes);
  index.message_index_length = indexes.size();
  chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_records_.clear();
  chunk_message_indexes_.clear();
  // Complete chunks reach the OS now: a SIGKILL loses only the open one.
  if (std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
}

void McapWriter::write_summary() {
  const uint64_t summary_start = offset_;
  std::vector<uint8_t> summary;
  std::vector<SummaryOffset> offsets;
  auto group = [&](Op op, auto&& write_records) {
    const std::size_t start = summary.size();
    write_records();
    if (summary.size() > start) {
      offsets.push_back({static_cast<uint8_t>(op), summary_start + start, summary.size() - start});
    }
  };
  group(Op::kSchema, [&] { for (const Schema& s : schemas_) encode(s, summary); });
  group(Op::kChannel, [&] { for (const Channel& c : channels_) encode(c, summary); });
  group(Op::kChunkIndex, [&] { for (const ChunkIndex& c : chunk_indexes_) encode(c, summary); });
  statistics_.schema_count = static_cast<uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<uint32_t>(channels_.size());
  group(Op::kStatistics, [&] { encode(statistics_, summary); });
  group(Op::kMetadataIndex, [&] { for (const MetadataIndex& m : metadata_indexes_) encode(m, summary); });
  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const SummaryOffset& o : offsets) encode(o, summary);
  encode_footer_without_crc({summary_start, summary_offset_start, 0}, summary);
  const uint32_t summary_crc = crc32_update(0, summary.data(), summary.size());
  ByteWriter w(summary);
  w.u32(summary_crc);
  w.bytes(kMagic, kMagicSize);
  write_out(summary);
}

void McapWriter::close() {
  if (file_ == nullptr) return;
  end_chunk();
  std::vector<uint8_t> data_end;
  encode_data_end(data_crc_, data_end);
  write_out(data_end);
  write_summary();
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) throw std::runtime_error(path_ + ": close failed: " + std::strerror(errno));
}

}  // namespace flisp::recording::mcap

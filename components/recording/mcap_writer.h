// Writes an indexed MCAP file: messages in compressed chunks, one MessageIndex
// per channel after each chunk, Schema/Channel/Metadata records in the data
// section, then DataEnd (data section CRC) and a summary (Schemas, Channels,
// ChunkIndexes, Statistics, MetadataIndexes, SummaryOffsets) with the footer's
// CRC. Each finished chunk is flushed to the OS, so a killed writer leaves
// every complete chunk on disk (`flisp record --recover` rebuilds the rest).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "components/recording/mcap_compression.h"
#include "components/recording/mcap_records.h"

namespace flisp::recording::mcap {

struct McapWriterOptions {
  Compression compression = Compression::kZstd;
  /// A chunk is closed once its uncompressed records reach this size [bytes].
  uint64_t chunk_size = uint64_t{4} << 20;
  std::string profile;  ///< Header profile ("" : no ROS profile, CDR with OMG IDL schemas)
  std::string library = "flisp";
};

class McapWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and the Header; throws
  /// std::runtime_error naming the file when it cannot.
  McapWriter(const std::string& path, const McapWriterOptions& options);
  /// Closes the file if close() was not called (errors are swallowed there).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Returns the new schema's id (1, 2, ...).
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the new channel's id (0, 1, ...). schema_id 0 means "no schema".
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata);
  void write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                     const uint8_t* data, std::size_t size);
  /// A Metadata record (in the data section, indexed in the summary).
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata);
  /// Writes the open chunk now (its messages reach the OS), whatever its size.
  void end_chunk();
  /// Writes the open chunk, DataEnd, the summary and the footer; closes the file.
  void close();

  const std::string& path() const { return path_; }
  /// Bytes in the file so far plus the open chunk's uncompressed records.
  uint64_t bytes_written() const { return offset_ + chunk_records_.size(); }
  /// Uncompressed bytes of the open (not yet written) chunk.
  uint64_t open_chunk_bytes() const { return chunk_records_.size(); }
  /// Bytes in the file so far (finished chunks and records).
  uint64_t file_bytes() const { return offset_; }

 private:
  void write_out(const std::vector<uint8_t>& bytes);  // to the file, into the data CRC
  void write_summary();

  std::string path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics statistics_;
  // The open chunk: its records, its time range, its per-channel message index.
  std::vector<uint8_t> chunk_records_;
  uint64_t chunk_start_time_ = 0;
  uint64_t chunk_end_time_ = 0;
  std::map<uint16_t, MessageIndex> chunk_message_indexes_;
};

}  // namespace flisp::recording::mcap

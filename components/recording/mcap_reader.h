// Reads MCAP files: checks the magic and the Header, reads and checks the
// summary through the footer (its CRC), walks the data section record by
// record (lengths, opcodes, the DataEnd CRC), and decompresses chunks (their
// CRC). Every problem is a McapError naming the file, the offset and the record.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "components/recording/mcap_error.h"
#include "components/recording/mcap_format.h"
#include "components/recording/mcap_records.h"

namespace flisp::recording::mcap {

struct McapSummary {
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;  ///< in file order
  bool has_statistics = false;
  Statistics statistics;
  std::vector<MetadataIndex> metadata_indexes;
};

/// One record of the data section, as a scan meets it.
struct RecordView {
  uint8_t opcode = 0;
  uint64_t offset = 0;  ///< of its opcode in the file
  const std::vector<uint8_t>* content = nullptr;
};

/// How a scan of the data section ended.
struct ScanEnd {
  bool data_end = false;  ///< reached the DataEnd record (and its CRC matched)
  uint64_t offset = 0;    ///< where the scan stopped: after DataEnd, or where the file is cut
  /// Without DataEnd: what cut it short ("file ends inside a Chunk record ...").
  std::string truncation;
};

class McapReader {
 public:
  enum class Summary { kRead, kIgnore };
  /// Opens `path`, checks the leading magic and the Header, and reads the
  /// summary when the file ends with the footer and magic (unless kIgnore:
  /// recovery reads only the data section, whatever state the summary is in).
  /// Throws McapError.
  explicit McapReader(const std::string& path, Summary summary = Summary::kRead);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& path() const { return path_; }
  uint64_t file_size() const { return file_size_; }
  const Header& header() const { return header_; }
  /// False for a file that was not closed (no footer) or has no summary.
  bool has_summary() const { return has_summary_; }
  /// Why has_summary() is false.
  const std::string& missing_summary_reason() const { return missing_summary_reason_; }
  const McapSummary& summary() const { return summary_; }

  /// Walks the data section from after the Header: checks each record's
  /// length against the file, refuses opcode 0 and MCAP opcodes that have no
  /// place there, skips private opcodes (0x80-0xFF), checks the DataEnd CRC
  /// (when not 0). With `allow_truncation` a file cut inside a record ends the
  /// scan (ScanEnd::truncation says where) instead of throwing.
  ScanEnd scan(const std::function<void(const RecordView&)>& visit, bool allow_truncation = false);

  /// A Chunk's decompressed records, checked against its uncompressed_crc.
  /// `content` is the Chunk record's content; `offset` its opcode's offset.
  std::vector<uint8_t> chunk_records(const std::vector<uint8_t>& content, uint64_t offset,
                                     ChunkHeader* header = nullptr) const;
  /// Reads the whole record at `offset` (whose opcode must be `expected`) and
  /// returns its content.
  std::vector<uint8_t> read_record(uint64_t offset, Op expected) const;
  /// `size` bytes at `offset`; throws McapError naming `what` if past the end.
  std::vector<uint8_t> read_at(uint64_t offset, uint64_t size, const char* what) const;

  /// Calls visit(opcode, uncompressed offset, cursor over the content) for each
  /// record inside decompressed chunk records; checks their lengths.
  void for_each_chunk_record(const std::vector<uint8_t>& records, uint64_t chunk_offset,
                             const std::function<void(uint8_t, uint64_t, ByteCursor&)>& visit) const;
  /// The label errors inside a chunk's records use as their "file".
  std::string chunk_context(uint64_t chunk_offset) const;

 private:
  void read_summary();
  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t file_size_ = 0;
  uint64_t data_start_ = 0;  // after the Header record
  Header header_;
  bool has_summary_ = false;
  std::string missing_summary_reason_;
  McapSummary summary_;
};

}  // namespace flisp::recording::mcap

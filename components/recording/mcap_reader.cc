#include "components/recording/mcap_reader.h"

#include <cerrno>
#include <cstring>

#include "components/recording/mcap_compression.h"
#include "components/recording/mcap_crc.h"
#include "components/recording/mcap_format.h"

namespace flisp::recording::mcap {

namespace {

// A record's content is read whole: refuse lengths no recording of ours reaches
// before allocating them.
constexpr uint64_t kMaxRecordContent = uint64_t{4} << 30;

uint64_t le64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

McapReader::McapReader(const std::string& path, Summary summary) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw McapError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  if (std::fseek(file_, 0, SEEK_END) != 0) {
    std::fclose(file_);
    throw McapError(path, 0, "", "cannot seek (not a regular file?)");
  }
  file_size_ = static_cast<uint64_t>(std::ftell(file_));
  try {
    if (file_size_ < kMagicSize) {
      throw McapError(path, 0, "", "file is " + std::to_string(file_size_) + " bytes, shorter than the MCAP magic");
    }
    const std::vector<uint8_t> magic = read_at(0, kMagicSize, "magic");
    if (std::memcmp(magic.data(), kMagic, kMagicSize) != 0) {
      throw McapError(path, 0, "", "not an MCAP file (the first 8 bytes are not the MCAP magic \\x89MCAP0\\r\\n)");
    }
    const std::vector<uint8_t> prefix = read_at(kMagicSize, kRecordPrefixSize, "Header");
    if (prefix[0] != static_cast<uint8_t>(Op::kHeader)) {
      throw McapError(path, kMagicSize, op_name(prefix[0]), "the first record must be a Header");
    }
    const std::vector<uint8_t> content = read_record(kMagicSize, Op::kHeader);
    ByteCursor in(content.data(), content.size(), path_, kMagicSize + kRecordPrefixSize, "Header");
    header_ = decode_header(in);
    data_start_ = kMagicSize + kRecordPrefixSize + content.size();
    if (summary == Summary::kRead) {
      read_summary();
    } else {
      missing_summary_reason_ = "the summary was not read";
    }
  } catch (...) {
    std::fclose(file_);
    throw;
  }
}

McapReader::~McapReader() { std::fclose(file_); }

std::vector<uint8_t> McapReader::read_at(uint64_t offset, uint64_t size, const char* what) const {
  if (offset > file_size_ || size > file_size_ - offset) {
    throw McapError(path_, offset, what,
                    "needs " + std::to_string(size) + " bytes but the file ends after " +
                        std::to_string(offset > file_size_ ? 0 : file_size_ - offset) + " (truncated?)");
  }
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fread(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw McapError(path_, offset, what, std::string("read failed: ") + std::strerror(errno));
  }
  return bytes;
}

std::vector<uint8_t> McapReader::read_record(uint64_t offset, Op expected) const {
  const char* name = op_name(static_cast<uint8_t>(expected));
  const std::vector<uint8_t> prefix = read_at(offset, kRecordPrefixSize, name);
  if (prefix[0] != static_cast<uint8_t>(expected)) {
    throw McapError(path_, offset, name, std::string("expected a ") + name + " record here, found " + op_name(prefix[0]));
  }
  const uint64_t length = le64(prefix.data() + 1);
  if (length > kMaxRecordContent) {
    throw McapError(path_, offset, name, "content length " + std::to_string(length) + " is beyond 4 GiB");
  }
  return read_at(offset + kRecordPrefixSize, length, name);
}

void McapReader::read_summary() {
  if (file_size_ < data_start_ + kFooterAndMagicSize) {
    missing_summary_reason_ = "the file is too short to hold a footer (it was not closed)";
    return;
  }
  const std::vector<uint8_t> tail = read_at(file_size_ - kMagicSize, kMagicSize, "trailing magic");
  if (std::memcmp(tail.data(), kMagic, kMagicSize) != 0) {
    missing_summary_reason_ = "the file does not end with the MCAP magic (it was not closed)";
    return;
  }
  const uint64_t footer_offset = file_size_ - kFooterAndMagicSize;
  const std::vector<uint8_t> prefix = read_at(footer_offset, kRecordPrefixSize, "Footer");
  if (prefix[0] != static_cast<uint8_t>(Op::kFooter)) {
    throw McapError(path_, footer_offset, "Footer",
                    std::string("the file ends with the magic but no Footer precedes it (found ") + op_name(prefix[0]) + ")");
  }
  if (le64(prefix.data() + 1) != kFooterContentSize) {
    throw McapError(path_, footer_offset, "Footer",
                    "content length " + std::to_string(le64(prefix.data() + 1)) + " must be 20");
  }
  const std::vector<uint8_t> content = read_at(footer_offset + kRecordPrefixSize, kFooterContentSize, "Footer");
  ByteCursor in(content.data(), content.size(), path_, footer_offset + kRecordPrefixSize, "Footer");
  const Footer footer = decode_footer(in);
  if (footer.summary_start == 0) {
    missing_summary_reason_ = "the footer says the file has no summary";
    return;
  }
  if (footer.summary_start < data_start_ || footer.summary_start > footer_offset) {
    throw McapError(path_, footer_offset, "Footer",
                    "summary_start " + std::to_string(footer.summary_start) + " is outside the file's records (" +
                        std::to_string(data_start_) + ".." + std::to_string(footer_offset) + ")");
  }
  const uint64_t summary_end =
      footer.summary_offset_start != 0 ? footer.summary_offset_start : footer_offset;
  if (summary_end < footer.summary_start || summary_end > footer_offset) {
    throw McapError(path_, footer_offset, "Footer",
                    "summary_offset_start " + std::to_string(footer.summary_offset_start) + " is outside the summary (" +
                        std::to_string(footer.summary_start) + ".." + std::to_string(footer_offset) + ")");
  }
  const std::vector<uint8_t> summary =
      read_at(footer.summary_start, footer_offset + kRecordPrefixSize + 16 - footer.summary_start, "summary");
  if (footer.summary_crc != 0) {
    const uint32_t crc = crc32_update(0, summary.data(), summary.size());
    if (crc != footer.summary_crc) {
      throw McapError(path_, footer_offset, "Footer",
                      "summary CRC mismatch: the footer says " + std::to_string(footer.summary_crc) +
                          ", the summary section's bytes give " + std::to_string(crc));
    }
  }
  // Records of the summary up to the footer (SummaryOffsets included, checked for shape).
  const uint64_t records_size = footer_offset - footer.summary_start;
  uint64_t pos = 0;
  while (pos < records_size) {
    const uint64_t at = footer.summary_start + pos;
    if (records_size - pos < kRecordPrefixSize) {
      throw McapError(path_, at, "summary", "a record prefix is cut off by the Footer");
    }
    const uint8_t opcode = summary[pos];
    const uint64_t length = le64(summary.data() + pos + 1);
    const char* name = op_name(opcode);
    if (length > records_size - pos - kRecordPrefixSize) {
      throw McapError(path_, at, name,
                      "content length " + std::to_string(length) + " runs past the Footer at offset " +
                          std::to_string(footer_offset));
    }
    ByteCursor rec(summary.data() + pos + kRecordPrefixSize, static_cast<std::size_t>(length), path_,
                   at + kRecordPrefixSize, name);
    switch (static_cast<Op>(opcode)) {
      case Op::kSchema: {
        Schema s = decode_schema(rec);
        summary_.schemas[s.id] = std::move(s);
        break;
      }
      case Op::kChannel: {
        Channel c = decode_channel(rec);
        summary_.channels[c.id] = std::move(c);
        break;
      }
      case Op::kChunkIndex: {
        ChunkIndex c = decode_chunk_index(rec);
        if (c.chunk_start_offset < data_start_ || c.chunk_start_offset > footer.summary_start ||
            c.chunk_length > footer.summary_start - c.chunk_start_offset) {
          throw McapError(path_, at, name,
                          "chunk_start_offset " + std::to_string(c.chunk_start_offset) + " + chunk_length " +
                              std::to_string(c.chunk_length) + " is outside the data section");
        }
        summary_.chunk_indexes.push_back(std::move(c));
        break;
      }
      case Op::kStatistics:
        summary_.statistics = decode_statistics(rec);
        summary_.has_statistics = true;
        break;
      case Op::kMetadataIndex:
        summary_.metadata_indexes.push_back(decode_metadata_index(rec));
        break;
      case Op::kSummaryOffset:
        decode_summary_offset(rec);
        break;
      case Op::kAttachmentIndex:
        break;  // attachments are not read by this library
      default:
        if (!is_private_op(opcode)) {
          throw McapError(path_, at, name, "this record does not belong in the summary section");
        }
    }
    pos += kRecordPrefixSize + length;
  }
  has_summary_ = true;
}

ScanEnd McapReader::scan(const std::function<void(const RecordView&)>& visit, bool allow_truncation) {
  // The DataEnd CRC covers every byte before DataEnd: the magic and the Header too.
  std::vector<uint8_t> start = read_at(0, data_start_, "Header");
  uint32_t crc = crc32_update(0, start.data(), start.size());
  uint64_t offset = data_start_;
  std::vector<uint8_t> content;
  auto cut = [&](const std::string& what) -> ScanEnd {
    if (!allow_truncation) throw McapError(path_, offset, "", what + " (was the writer stopped? try 'flisp record --recover')");
    return ScanEnd{false, offset, "at offset " + std::to_string(offset) + ": " + what};
  };
  while (true) {
    if (offset == file_size_) return cut("the file ends without a DataEnd record");
    if (file_size_ - offset < kRecordPrefixSize) return cut("the file ends inside a record's opcode and length");
    const std::vector<uint8_t> prefix = read_at(offset, kRecordPrefixSize, "record");
    const uint8_t opcode = prefix[0];
    const uint64_t length = le64(prefix.data() + 1);
    const char* name = op_name(opcode);
    if (opcode == 0) throw McapError(path_, offset, name, "opcode 0x00 is not a valid record (corrupt data?)");
    if (!is_known_op(opcode) && !is_private_op(opcode)) {
      throw McapError(path_, offset, name, "unknown opcode (reserved by MCAP, not defined by version 0)");
    }
    if (opcode == static_cast<uint8_t>(Op::kHeader) || opcode == static_cast<uint8_t>(Op::kFooter)) {
      throw McapError(path_, offset, name, "this record does not belong in the data section");
    }
    if (length > file_size_ - offset - kRecordPrefixSize) {
      return cut(std::string("the file ends inside a ") + name + " record (content length " + std::to_string(length) +
                 ", " + std::to_string(file_size_ - offset - kRecordPrefixSize) + " bytes left)");
    }
    if (length > kMaxRecordContent) {
      throw McapError(path_, offset, name, "content length " + std::to_string(length) + " is beyond 4 GiB");
    }
    content = read_at(offset + kRecordPrefixSize, length, name);
    if (opcode == static_cast<uint8_t>(Op::kDataEnd)) {
      ByteCursor in(content.data(), content.size(), path_, offset + kRecordPrefixSize, name);
      const uint32_t expected = in.u32("data_section_crc");
      if (expected != 0 && expected != crc) {
        throw McapError(path_, offset, name,
                        "data section CRC mismatch: DataEnd says " + std::to_string(expected) +
                            ", the bytes before it give " + std::to_string(crc));
      }
      return ScanEnd{true, offset + kRecordPrefixSize + length, ""};
    }
    crc = crc32_update(crc, prefix.data(), prefix.size());
    crc = crc32_update(crc, content.data(), content.size());
    visit(RecordView{opcode, offset, &content});
    offset += kRecordPrefixSize + length;
  }
}

std::string McapReader::chunk_context(uint64_t chunk_offset) const {
  return path_ + " (the Chunk at offset " + std::to_string(chunk_offset) + ", uncompressed records)";
}

std::vector<uint8_t> McapReader::chunk_records(const std::vector<uint8_t>& content, uint64_t offset,
                                               ChunkHeader* header_out) const {
  ByteCursor in(content.data(), content.size(), path_, offset + kRecordPrefixSize, "Chunk");
  const ChunkHeader header = decode_chunk_header(in);
  std::size_t size = 0;
  const uint8_t* data = in.rest(size);
  if (header.records_size != size) {
    throw McapError(path_, offset, "Chunk",
                    "records length " + std::to_string(header.records_size) + " disagrees with the record's " +
                        std::to_string(size) + " remaining bytes");
  }
  std::vector<uint8_t> records;
  try {
    records = decompress(header.compression, data, size, header.uncompressed_size);
  } catch (const std::runtime_error& error) {
    throw McapError(path_, offset, "Chunk", error.what());
  }
  if (header.uncompressed_crc != 0) {
    const uint32_t crc = crc32_update(0, records.data(), records.size());
    if (crc != header.uncompressed_crc) {
      throw McapError(path_, offset, "Chunk",
                      "CRC mismatch: uncompressed_crc says " + std::to_string(header.uncompressed_crc) +
                          ", the decompressed records give " + std::to_string(crc));
    }
  }
  if (header_out != nullptr) *header_out = header;
  return records;
}

void McapReader::for_each_chunk_record(const std::vector<uint8_t>& records, uint64_t chunk_offset,
                                       const std::function<void(uint8_t, uint64_t, ByteCursor&)>& visit) const {
  const std::string context = chunk_context(chunk_offset);
  uint64_t pos = 0;
  while (pos < records.size()) {
    if (records.size() - pos < kRecordPrefixSize) {
      throw McapError(context, pos, "", "the records end inside a record's opcode and length");
    }
    const uint8_t opcode = records[pos];
    const uint64_t length = le64(records.data() + pos + 1);
    const char* name = op_name(opcode);
    if (length > records.size() - pos - kRecordPrefixSize) {
      throw McapError(context, pos, name,
                      "content length " + std::to_string(length) + " runs past the chunk's records (" +
                          std::to_string(records.size() - pos - kRecordPrefixSize) + " bytes left)");
    }
    const bool allowed = opcode == static_cast<uint8_t>(Op::kSchema) || opcode == static_cast<uint8_t>(Op::kChannel) ||
                         opcode == static_cast<uint8_t>(Op::kMessage) || is_private_op(opcode);
    if (!allowed) throw McapError(context, pos, name, "this record does not belong inside a Chunk");
    ByteCursor in(records.data() + pos + kRecordPrefixSize, static_cast<std::size_t>(length), context,
                  pos + kRecordPrefixSize, name);
    visit(opcode, pos, in);
    pos += kRecordPrefixSize + length;
  }
}

}  // namespace flisp::recording::mcap

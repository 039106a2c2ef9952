// MCAP's constants (foxglove/mcap website/docs/spec): the magic, the record
// opcodes, and the names our errors give them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace flisp::recording::mcap {

/// "\x89MCAP0\r\n": starts and ends every file.
inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kMagicSize = sizeof kMagic;
/// Opcode u8 + content length u64 before every record's content.
inline constexpr std::size_t kRecordPrefixSize = 9;
/// The Footer's content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr std::size_t kFooterContentSize = 20;
/// A closed file ends with the Footer record and the magic.
inline constexpr std::size_t kFooterAndMagicSize = kRecordPrefixSize + kFooterContentSize + kMagicSize;

enum class Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// "Chunk", "Message", ...; "opcode 0xNN" for opcodes MCAP does not define.
const char* op_name(uint8_t opcode);
/// Opcodes 0x01-0x0F are MCAP's; 0x80-0xFF are private records readers skip.
inline bool is_known_op(uint8_t opcode) { return opcode >= 0x01 && opcode <= 0x0F; }
inline bool is_private_op(uint8_t opcode) { return opcode >= 0x80; }

}  // namespace flisp::recording::mcap

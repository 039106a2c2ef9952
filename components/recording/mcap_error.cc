#include "components/recording/mcap_error.h"

#include "components/recording/mcap_format.h"

namespace flisp::recording::mcap {

namespace {
std::string describe(const std::string& file, uint64_t offset, const std::string& record,
                     const std::string& message) {
  return file + ": offset " + std::to_string(offset) + ": " + (record.empty() ? "" : record + ": ") +
         message;
}
}  // namespace

McapError::McapError(const std::string& file, uint64_t offset, const std::string& record,
                     const std::string& message)
    : std::runtime_error(describe(file, offset, record, message)),
      file_(file),
      offset_(offset),
      record_(record),
      message_(message) {}

const char* op_name(uint8_t opcode) {
  switch (static_cast<Op>(opcode)) {
    case Op::kHeader: return "Header";
    case Op::kFooter: return "Footer";
    case Op::kSchema: return "Schema";
    case Op::kChannel: return "Channel";
    case Op::kMessage: return "Message";
    case Op::kChunk: return "Chunk";
    case Op::kMessageIndex: return "MessageIndex";
    case Op::kChunkIndex: return "ChunkIndex";
    case Op::kAttachment: return "Attachment";
    case Op::kAttachmentIndex: return "AttachmentIndex";
    case Op::kStatistics: return "Statistics";
    case Op::kMetadata: return "Metadata";
    case Op::kMetadataIndex: return "MetadataIndex";
    case Op::kSummaryOffset: return "SummaryOffset";
    case Op::kDataEnd: return "DataEnd";
  }
  static thread_local char name[16];
  static const char* hex = "0123456789abcdef";
  std::string text = std::string("opcode 0x") + hex[opcode >> 4] + hex[opcode & 15];
  text.copy(name, sizeof name - 1);
  name[text.size()] = '\0';
  return name;
}

}  // namespace flisp::recording::mcap

#include "components/mavlink/mavlink_parser.h"

#include "components/mavlink/mavlink_crc.h"

namespace flisp::mavlink {

const char* reject_name(Reject reason) {
  switch (reason) {
    case Reject::kBadCrc: return "bad CRC";
    case Reject::kTruncated: return "truncated frame";
    case Reject::kUnknownIncompat: return "unknown incompat flag";
    case Reject::kUnknownMessage: return "unknown message id";
    case Reject::kPayloadTooLong: return "payload longer than the message";
  }
  return "?";
}

Parser::Parser(FrameHandler on_frame) : on_frame_(std::move(on_frame)) {}

void Parser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  while (parse_one() == Step::kConsumed) {
  }
  // Keep only the unparsed tail (at most one frame, 280 bytes).
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
  start_ = 0;
}

void Parser::finish() {
  if (buffer_.size() > start_) {
    // parse_one stops only at a 0xFD whose frame is incomplete.
    reject(Reject::kTruncated, buffer_.size() - start_);
  }
  buffer_.clear();
  start_ = 0;
}

void Parser::reject(Reject reason, std::size_t bytes_dropped) {
  ++stats_.rejected[static_cast<std::size_t>(reason)];
  start_ += bytes_dropped;
}

Parser::Step Parser::parse_one() {
  const std::size_t available = buffer_.size() - start_;
  if (available == 0) return Step::kNeedMore;
  const std::uint8_t* p = buffer_.data() + start_;
  if (p[0] != kStx) {
    ++stats_.skipped_bytes;
    ++start_;
    return Step::kConsumed;
  }
  // A rejected header drops only its 0xFD: the real frame may start inside it.
  if (available < 3) return Step::kNeedMore;
  const std::uint8_t len = p[1];
  const std::uint8_t incompat = p[2];
  if ((incompat & ~kIncompatSigned) != 0) {
    reject(Reject::kUnknownIncompat, 1);
    return Step::kConsumed;
  }
  if (available < kHeaderSize) return Step::kNeedMore;
  const std::uint32_t msgid = p[7] | (p[8] << 8) | (static_cast<std::uint32_t>(p[9]) << 16);
  const MessageInfo* info = message_info(msgid);
  if (info != nullptr && len > info->full_length) {
    reject(Reject::kPayloadTooLong, 1);
    return Step::kConsumed;
  }
  const std::size_t size = kHeaderSize + len + kChecksumSize + ((incompat & kIncompatSigned) ? kSignatureSize : 0);
  if (available < size) return Step::kNeedMore;
  if (info == nullptr) {
    // Without CRC_EXTRA nothing in it can be trusted, not even its sequence
    // number; it is skipped whole (the peer's other messages, e.g. PX4's SYS_STATUS).
    reject(Reject::kUnknownMessage, size);
    return Step::kConsumed;
  }
  std::uint16_t crc = crc_accumulate(p + 1, kHeaderSize - 1 + len);
  crc = crc_accumulate(info->crc_extra, crc);
  const std::uint16_t wire_crc = static_cast<std::uint16_t>(p[kHeaderSize + len] | (p[kHeaderSize + len + 1] << 8));
  if (crc != wire_crc) {
    reject(Reject::kBadCrc, 1);
    return Step::kConsumed;
  }
  Frame frame;
  frame.incompat_flags = incompat;
  frame.compat_flags = p[3];
  frame.seq = p[4];
  frame.sysid = p[5];
  frame.compid = p[6];
  frame.msgid = msgid;
  frame.wire_length = len;
  frame.payload.assign(p + kHeaderSize, p + kHeaderSize + len);
  frame.payload.resize(info->full_length, 0);  // the sender cut trailing zeros
  start_ += size;
  ++stats_.frames;
  if (incompat & kIncompatSigned) ++stats_.signed_frames;
  note_sequence(frame.sysid, frame.compid, frame.seq);
  on_frame_(frame);
  return Step::kConsumed;
}

void Parser::note_sequence(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq) {
  const auto key = std::make_pair(sysid, compid);
  const auto it = last_seq_.find(key);
  if (it != last_seq_.end()) {
    stats_.lost_frames += static_cast<std::uint8_t>(seq - it->second - 1);
    it->second = seq;
  } else {
    last_seq_.emplace(key, seq);
  }
}

}  // namespace flisp::mavlink

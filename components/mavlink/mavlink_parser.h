// A streaming MAVLink 2 parser: bytes in pieces of any size (serial reads, UDP
// datagrams holding several frames), frames out through a callback. Bytes that
// cannot start a frame are skipped until the next 0xFD; every frame dropped is
// counted with its reason. Frames of unknown message ids cannot be validated
// (no CRC_EXTRA) and are skipped whole.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "components/mavlink/mavlink_frame.h"

namespace flisp::mavlink {

enum class Reject : int {
  kBadCrc,            ///< the checksum does not match (or garbage that looked like a header)
  kTruncated,         ///< the input ended (finish()) in the middle of a frame
  kUnknownIncompat,   ///< an incompat flag other than 0x01 (signed): cannot be read
  kUnknownMessage,    ///< no CRC_EXTRA for the message id: skipped unvalidated
  kPayloadTooLong,    ///< len above the message's full length with extensions
};
constexpr std::size_t kRejectReasons = 5;
/// "bad CRC", "truncated", ...
const char* reject_name(Reject reason);

struct ParserStats {
  std::uint64_t frames = 0;          ///< frames delivered
  std::uint64_t signed_frames = 0;   ///< of those, signed (signature skipped, not verified)
  std::uint64_t skipped_bytes = 0;   ///< bytes outside any delivered or counted frame
  std::uint64_t lost_frames = 0;     ///< sequence gaps summed over every (sysid, compid)
  std::array<std::uint64_t, kRejectReasons> rejected{};

  std::uint64_t rejected_count(Reject reason) const { return rejected[static_cast<std::size_t>(reason)]; }
};

class Parser {
 public:
  using FrameHandler = std::function<void(const Frame&)>;
  explicit Parser(FrameHandler on_frame);

  /// Parses what it can; an incomplete frame at the end waits for more bytes.
  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const std::vector<std::uint8_t>& bytes) { feed(bytes.data(), bytes.size()); }
  /// The input has ended (end of a UDP datagram: frames never span datagrams,
  /// or end of a file): an incomplete frame still waiting is counted truncated.
  void finish();

  const ParserStats& stats() const { return stats_; }

 private:
  enum class Step { kNeedMore, kConsumed };
  // Tries to take one frame (or one rejected byte) from the front of buffer_.
  Step parse_one();
  void reject(Reject reason, std::size_t bytes_dropped);
  void note_sequence(std::uint8_t sysid, std::uint8_t compid, std::uint8_t seq);

  FrameHandler on_frame_;
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;  // first unparsed byte of buffer_
  ParserStats stats_;
  std::map<std::pair<std::uint8_t, std::uint8_t>, std::uint8_t> last_seq_;
};

}  // namespace flisp::mavlink

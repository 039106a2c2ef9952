// Fuzz target for the MAVLink 2 parser (components/mavlink): bytes -> Parser,
// fed whole and again in pieces whose sizes come from the input, then every
// frame decoded as its message and encoded again. libFuzzer's entry point;
// built with clang (FLISP_FUZZ=ON) or with fuzz_driver.cc's standalone main
// (ctest fuzz_mavlink_short).
//
// Acceptable: anything but a crash, a hang, an exception, or these (abort):
// a frame whose payload is not its message's full length, pieces that give
// other frames or counts than the whole input, a frame count that disagrees
// with the stats, or a decoded message that does not encode and parse back to
// the same payload.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_crc.h"
#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using namespace flisp::mavlink;

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int { kNoFrame, kFrames };
int g_outcome = kNoFrame;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "mavlink_fuzz: %s\n", what);
  std::abort();
}

void append(std::string& input, const std::vector<std::uint8_t>& frame) {
  input.append(reinterpret_cast<const char*>(frame.data()), frame.size());
}

// Seeds made with the library's encoder: one frame of each message, a signed
// frame, and frames behind garbage with a stray 0xFD.
std::vector<std::string> seeds() {
  Sender sender{1, 1, 250};
  std::string all, garbage = std::string("\x00\xFD\x03\x80", 4), acks;
  append(all, encode_message(sender, companion_heartbeat()));
  Attitude att;
  att.roll = 0.5f;
  att.time_boot_ms = 99;
  append(all, encode_message(sender, att));
  LocalPositionNed pos;
  pos.z = -2.5f;
  append(all, encode_message(sender, pos));
  append(all, encode_message(sender, set_offboard_mode_command(1, 1)));
  CommandAck ack;
  ack.command = 176;
  ack.result_param2 = -1;
  append(acks, encode_message(sender, ack));
  append(all, encode_message(sender, velocity_setpoint_ned({1, 2, 3, 0.5f}, 7, 1, 1)));
  PositionTargetLocalNed target;
  target.type_mask = kTypeMaskVelocityYaw;
  append(all, encode_message(sender, target));
  std::vector<std::uint8_t> signed_frame = encode_message(sender, companion_heartbeat());
  signed_frame[2] = kIncompatSigned;  // then the CRC again, and a signature behind it
  const std::uint16_t crc = crc_accumulate(message_info(Heartbeat::kId)->crc_extra,
                                           crc_accumulate(signed_frame.data() + 1, signed_frame.size() - 3));
  signed_frame[signed_frame.size() - 2] = static_cast<std::uint8_t>(crc);
  signed_frame[signed_frame.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
  signed_frame.insert(signed_frame.end(), kSignatureSize, 0x5A);
  std::string signed_input;
  append(signed_input, signed_frame);
  garbage += acks + all;
  return {all, garbage, acks, signed_input};
}

struct Run {
  std::vector<Frame> frames;
  ParserStats stats;
};

Run parse(const std::uint8_t* data, std::size_t size, bool in_pieces) {
  Run run;
  Parser parser([&](const Frame& f) { run.frames.push_back(f); });
  std::size_t at = 0;
  std::size_t piece_index = 0;
  while (at < size) {
    // piece sizes 1..16 taken from the input itself, so mutations vary them
    const std::size_t piece = in_pieces ? 1 + (data[piece_index++ % size] & 0x0F) : size;
    const std::size_t n = std::min(piece, size - at);
    parser.feed(data + at, n);
    at += n;
  }
  parser.finish();
  run.stats = parser.stats();
  return run;
}

template <typename Message>
void check_reencodes(const Frame& frame) {
  const std::optional<Message> message = decode_as<Message>(frame);
  if (!message) return;
  Sender sender{frame.sysid, frame.compid, frame.seq};
  std::vector<Frame> again;
  Parser parser([&](const Frame& f) { again.push_back(f); });
  parser.feed(encode_message(sender, *message));
  if (again.size() != 1 || again[0].payload != frame.payload || again[0].seq != frame.seq) {
    fail("a decoded message does not encode and parse back to the same payload");
  }
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"mavlink_fuzz_driver", "mavlink_fuzz_crash.bin", {"gave no frame", "gave frames"},
                                 &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Run whole = parse(data, size, false);
  const Run pieces = parse(data, size, true);
  if (whole.frames.size() != whole.stats.frames) fail("frames miscounted");
  if (pieces.frames.size() != whole.frames.size() || pieces.stats.rejected != whole.stats.rejected ||
      pieces.stats.lost_frames != whole.stats.lost_frames || pieces.stats.skipped_bytes != whole.stats.skipped_bytes) {
    fail("input in pieces parsed differently from the whole");
  }
  for (std::size_t i = 0; i < whole.frames.size(); ++i) {
    const Frame& f = whole.frames[i];
    const MessageInfo* info = message_info(f.msgid);
    if (info == nullptr) fail("a frame of an unknown message id");
    if (f.payload.size() != info->full_length || f.wire_length > info->full_length) fail("a payload of the wrong length");
    if (f.payload != pieces.frames[i].payload || f.seq != pieces.frames[i].seq) fail("pieces gave another frame");
    check_reencodes<Heartbeat>(f);
    check_reencodes<Attitude>(f);
    check_reencodes<LocalPositionNed>(f);
    check_reencodes<CommandLong>(f);
    check_reencodes<CommandAck>(f);
    check_reencodes<SetPositionTargetLocalNed>(f);
    check_reencodes<PositionTargetLocalNed>(f);
  }
  g_outcome = whole.frames.empty() ? kNoFrame : kFrames;
  return 0;
}

// components/mavlink: the streaming parser on split, concatenated and
// garbage-prefixed input, each rejection reason, signed frames, and the
// per-(sysid, compid) sequence gap count.
#include <catch2/catch.hpp>

#include "components/mavlink/mavlink_crc.h"
#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"
#include "tests/mavlink/mavlink_fields.h"

using namespace flisp::mavlink;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Collect {
  std::vector<Frame> frames;
  Parser parser{[this](const Frame& f) { frames.push_back(f); }};
};

Bytes concat(const std::vector<Bytes>& parts) {
  Bytes all;
  for (const Bytes& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// Rewrites a frame's CRC after a header edit, with `crc_extra` (the message's).
void recrc(Bytes& frame, std::uint8_t crc_extra) {
  const std::size_t len = frame[1];
  std::uint16_t crc = crc_accumulate(frame.data() + 1, kHeaderSize - 1 + len);
  crc = crc_accumulate(crc_extra, crc);
  frame[kHeaderSize + len] = static_cast<std::uint8_t>(crc);
  frame[kHeaderSize + len + 1] = static_cast<std::uint8_t>(crc >> 8);
}

Bytes heartbeat_frame(Sender& sender) {
  Heartbeat hb = companion_heartbeat();
  hb.custom_mode = 0x60000;
  return encode_message(sender, hb);
}

}  // namespace

TEST_CASE("frames split at every byte boundary and concatenated come out whole") {
  Sender sender{42, 191, 0};
  const std::vector<Bytes> frames = flisp::mavlink::test::sample_frames(sender);
  const Bytes all = concat(frames);
  for (std::size_t piece : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{13}, all.size()}) {
    Collect c;
    for (std::size_t at = 0; at < all.size(); at += piece) {
      c.parser.feed(all.data() + at, std::min(piece, all.size() - at));
    }
    c.parser.finish();
    INFO("pieces of " << piece << " bytes");
    REQUIRE(c.frames.size() == frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      CHECK(c.frames[i].seq == i);
      CHECK(c.frames[i].sysid == 42);
      CHECK(c.frames[i].compid == 191);
      CHECK(c.frames[i].msgid == frames[i][7]);
    }
    CHECK(c.parser.stats().frames == frames.size());
    CHECK(c.parser.stats().lost_frames == 0);
    CHECK(c.parser.stats().skipped_bytes == 0);
    for (std::size_t r = 0; r < kRejectReasons; ++r) CHECK(c.parser.stats().rejected[r] == 0);
  }
}

TEST_CASE("garbage before and between frames is skipped, including stray 0xFD") {
  Sender sender;
  const Bytes a = heartbeat_frame(sender);
  const Bytes b = encode_message(sender, arm_command(1, 1, true));
  // 0xFD then 0x03, 0x80: an incompat flag we do not know, so not a frame.
  const Bytes garbage1 = {0x00, 0x55, 0xFD, 0x03, 0x80, 0x11};
  // 0xFD, len 0, flags 0, ... msgid 0 and a wrong CRC: a bad CRC, then resync.
  const Bytes garbage2 = {0xFD, 0x00, 0x00, 0x00, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x12, 0x34};
  Collect c;
  c.parser.feed(concat({garbage1, a, garbage2, b, {0x42}}));
  c.parser.finish();
  REQUIRE(c.frames.size() == 2);
  CHECK(c.frames[0].msgid == 0);
  CHECK(decode_as<CommandLong>(c.frames[1])->command == 400);
  const ParserStats& s = c.parser.stats();
  CHECK(s.rejected_count(Reject::kUnknownIncompat) == 1);
  CHECK(s.rejected_count(Reject::kBadCrc) == 1);
  CHECK(s.rejected_count(Reject::kTruncated) == 0);
  // every byte not in a frame: garbage1 but its 0xFD, garbage2 but its 0xFD, and 0x42
  CHECK(s.skipped_bytes == (garbage1.size() - 1) + (garbage2.size() - 1) + 1);
}

TEST_CASE("a wrong CRC is rejected and the next frame still read") {
  Sender sender;
  Bytes bad = heartbeat_frame(sender);
  bad[12] ^= 0x01;  // a payload bit
  const Bytes good = heartbeat_frame(sender);
  Collect c;
  c.parser.feed(concat({bad, good}));
  REQUIRE(c.frames.size() == 1);
  CHECK(c.frames[0].seq == 1);
  CHECK(c.parser.stats().rejected_count(Reject::kBadCrc) == 1);
}

TEST_CASE("CRC_EXTRA is part of the CRC") {
  Sender sender;
  Bytes frame = heartbeat_frame(sender);
  recrc(frame, 51);  // HEARTBEAT's CRC_EXTRA is 50
  Collect c;
  c.parser.feed(frame);
  CHECK(c.frames.empty());
  CHECK(c.parser.stats().rejected_count(Reject::kBadCrc) == 1);
}

TEST_CASE("a frame cut short is counted truncated when the input ends") {
  Sender sender;
  const Bytes frame = heartbeat_frame(sender);
  for (std::size_t cut : {std::size_t{1}, std::size_t{2}, std::size_t{5}, frame.size() - 1}) {
    Collect c;
    c.parser.feed(frame.data(), cut);
    CHECK(c.frames.empty());
    CHECK(c.parser.stats().rejected_count(Reject::kTruncated) == 0);  // it may still come
    c.parser.finish();
    INFO("first " << cut << " bytes");
    CHECK(c.parser.stats().rejected_count(Reject::kTruncated) == 1);
    // and the parser starts afresh
    c.parser.feed(frame);
    CHECK(c.frames.size() == 1);
  }
}

TEST_CASE("unknown incompat flags are rejected") {
  Sender sender;
  for (std::uint8_t flag : {std::uint8_t{0x02}, std::uint8_t{0x80}, std::uint8_t{0x03}}) {
    Bytes frame = heartbeat_frame(sender);
    frame[2] = flag;
    recrc(frame, 50);  // a correct CRC: only the flag is wrong
    Collect c;
    c.parser.feed(frame);
    c.parser.finish();
    CHECK(c.frames.empty());
    CHECK(c.parser.stats().rejected_count(Reject::kUnknownIncompat) == 1);
  }
}

TEST_CASE("signed frames are accepted, their 13-byte signature skipped") {
  Sender sender;
  Bytes frame = heartbeat_frame(sender);
  frame[2] = kIncompatSigned;
  recrc(frame, 50);
  for (std::uint8_t i = 0; i < kSignatureSize; ++i) frame.push_back(static_cast<std::uint8_t>(0xFD - i));
  const Bytes next = heartbeat_frame(sender);
  Collect c;
  c.parser.feed(concat({frame, next}));
  c.parser.finish();
  REQUIRE(c.frames.size() == 2);
  CHECK(c.frames[0].incompat_flags == kIncompatSigned);
  CHECK(decode_as<Heartbeat>(c.frames[0])->custom_mode == 0x60000);
  CHECK(c.parser.stats().signed_frames == 1);
  CHECK(c.parser.stats().skipped_bytes == 0);
}

TEST_CASE("unknown message ids are counted and skipped whole") {
  Sender sender;
  Bytes unknown = heartbeat_frame(sender);
  unknown[7] = 1;  // SYS_STATUS: not in our table, its CRC cannot be checked
  unknown[kHeaderSize] = 0xFD;  // a 0xFD inside it must not start a frame
  const Bytes good = heartbeat_frame(sender);
  Collect c;
  c.parser.feed(concat({unknown, good}));
  c.parser.finish();
  REQUIRE(c.frames.size() == 1);
  CHECK(c.frames[0].seq == 1);
  CHECK(c.parser.stats().rejected_count(Reject::kUnknownMessage) == 1);
  CHECK(c.parser.stats().skipped_bytes == 0);
}

TEST_CASE("a payload longer than the message's full length is rejected") {
  // COMMAND_ACK is 10 bytes with extensions: an 11-byte one is not a COMMAND_ACK.
  Bytes frame = {kStx, 11, 0, 0, 0, 1, 1, 77, 0, 0};
  for (int i = 0; i < 11; ++i) frame.push_back(static_cast<std::uint8_t>(i + 1));
  frame.resize(frame.size() + 2);
  recrc(frame, 143);
  Collect c;
  c.parser.feed(frame);
  c.parser.finish();
  CHECK(c.frames.empty());
  CHECK(c.parser.stats().rejected_count(Reject::kPayloadTooLong) == 1);

  // the full 10 bytes are fine
  frame = {kStx, 10, 0, 0, 0, 1, 1, 77, 0, 0};
  for (int i = 0; i < 10; ++i) frame.push_back(static_cast<std::uint8_t>(i + 1));
  frame.resize(frame.size() + 2);
  recrc(frame, 143);
  c.parser.feed(frame);
  REQUIRE(c.frames.size() == 1);
  CHECK(decode_as<CommandAck>(c.frames[0])->target_component == 10);
}

TEST_CASE("sequence gaps are counted per sysid and compid, mod 256") {
  Sender a{1, 1, 250};
  Sender b{2, 1, 0};
  Sender a2{1, 2, 100};
  Collect c;
  for (int i = 0; i < 10; ++i) {
    c.parser.feed(heartbeat_frame(a));   // 250..255, 0..3: no gap across the wrap
    c.parser.feed(heartbeat_frame(b));
    c.parser.feed(heartbeat_frame(a2));
  }
  CHECK(c.parser.stats().lost_frames == 0);
  heartbeat_frame(a);  // seq 4 lost
  heartbeat_frame(a);  // seq 5 lost
  c.parser.feed(heartbeat_frame(a));
  CHECK(c.parser.stats().lost_frames == 2);
  b.next_seq = static_cast<std::uint8_t>(b.next_seq + 200);  // 200 lost from (2, 1)
  c.parser.feed(heartbeat_frame(b));
  CHECK(c.parser.stats().lost_frames == 202);
  c.parser.feed(heartbeat_frame(a2));  // (1, 2) continues without a gap
  CHECK(c.parser.stats().lost_frames == 202);
  CHECK(c.parser.stats().frames == 33);
}

TEST_CASE("reject reasons have names") {
  CHECK(std::string(reject_name(Reject::kBadCrc)) == "bad CRC");
  CHECK(std::string(reject_name(Reject::kTruncated)) == "truncated frame");
  CHECK(std::string(reject_name(Reject::kUnknownIncompat)) == "unknown incompat flag");
  CHECK(std::string(reject_name(Reject::kUnknownMessage)) == "unknown message id");
  CHECK(std::string(reject_name(Reject::kPayloadTooLong)) == "payload longer than the message");
}

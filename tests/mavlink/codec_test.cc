// components/mavlink: the CRC, the frame encoder (zero trimming, CRC_EXTRA),
// every message's round trip, and the PX4 helpers.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "components/mavlink/mavlink_crc.h"
#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"

using namespace flisp::mavlink;

namespace {

std::vector<Frame> parse_all(const std::vector<std::uint8_t>& bytes, ParserStats* stats = nullptr) {
  std::vector<Frame> frames;
  Parser parser([&](const Frame& f) { frames.push_back(f); });
  parser.feed(bytes);
  parser.finish();
  if (stats != nullptr) *stats = parser.stats();
  return frames;
}

template <typename Message>
Message round_trip(const Message& message) {
  Sender sender;
  const std::vector<Frame> frames = parse_all(encode_message(sender, message));
  REQUIRE(frames.size() == 1);
  const std::optional<Message> back = decode_as<Message>(frames[0]);
  REQUIRE(back.has_value());
  // encode() writes every field, so equal payloads mean equal fields.
  CHECK(back->encode() == message.encode());
  return *back;
}

}  // namespace

TEST_CASE("CRC-16/MCRF4XX check value") {
  const char* text = "123456789";
  CHECK(crc_accumulate(reinterpret_cast<const std::uint8_t*>(text), std::strlen(text)) == 0x6F91);
}

TEST_CASE("a HEARTBEAT frame is byte for byte the one node-mavlink writes") {
  // node-mavlink's MavLinkProtocolV2(42, 191).serialize(heartbeat, 250) for
  // custom_mode 0x60000, type 2, autopilot 12, base_mode 157, status 4, version 3.
  const std::vector<std::uint8_t> expected = {0xfd, 0x09, 0x00, 0x00, 0xfa, 0x2a, 0xbf, 0x00, 0x00, 0x00, 0x00,
                                              0x00, 0x06, 0x00, 0x02, 0x0c, 0x9d, 0x04, 0x03, 0x41, 0x09};
  Sender sender{42, 191, 250};
  Heartbeat hb;
  hb.custom_mode = 0x60000;
  hb.type = 2;
  hb.autopilot = 12;
  hb.base_mode = 157;
  hb.system_status = 4;
  hb.mavlink_version = 3;
  CHECK(encode_message(sender, hb) == expected);
  CHECK(sender.next_seq == 251);
}

TEST_CASE("the sequence number wraps at 256") {
  Sender sender{1, 1, 255};
  CHECK(encode_message(sender, Heartbeat{})[4] == 255);
  CHECK(encode_message(sender, Heartbeat{})[4] == 0);
}

TEST_CASE("trailing zeros of the payload are cut, byte 0 stays") {
  Sender sender;
  Attitude att;
  att.time_boot_ms = 1;  // only byte 0 is not zero
  std::vector<std::uint8_t> frame = encode_message(sender, att);
  CHECK(frame[1] == 1);
  CHECK(frame.size() == kHeaderSize + 1 + kChecksumSize);

  const std::vector<std::uint8_t> zeros = encode_message(sender, Attitude{});
  CHECK(zeros[1] == 1);  // an all-zero payload keeps one byte

  att.pitchspeed = 2.0f;  // the last non-zero byte: the f32's top byte at offset 23
  frame = encode_message(sender, att);
  CHECK(frame[1] == 24);

  // and the receiver pads back to the full 28 bytes
  const std::vector<Frame> frames = parse_all(frame);
  REQUIRE(frames.size() == 1);
  CHECK(frames[0].wire_length == 24);
  CHECK(frames[0].payload.size() == 28);
  CHECK(decode_as<Attitude>(frames[0])->pitchspeed == 2.0f);
  CHECK(decode_as<Attitude>(frames[0])->yawspeed == 0.0f);
}

TEST_CASE("the encoder refuses unknown ids and long payloads") {
  Sender sender;
  CHECK_THROWS_WITH(encode_frame(sender, 1, Payload(3, 1)), Catch::Contains("no CRC_EXTRA for message id 1"));
  CHECK_THROWS_WITH(encode_frame(sender, 0, Payload(10, 1)), Catch::Contains("HEARTBEAT payload of 10 bytes"));
  CHECK_THROWS_WITH(Heartbeat::decode(Payload(10, 1)), Catch::Contains("HEARTBEAT payload of 10 bytes"));
  CHECK(sender.next_seq == 0);
}

TEST_CASE("every message survives a round trip") {
  Heartbeat hb;
  hb.custom_mode = 0xDEADBEEF;
  hb.type = 18;
  hb.autopilot = 8;
  hb.base_mode = 0x81;
  hb.system_status = 3;
  hb.mavlink_version = 3;
  CHECK(round_trip(hb).custom_mode == 0xDEADBEEF);

  Attitude att;
  att.time_boot_ms = 4000000000u;
  att.roll = -0.5f;
  att.pitch = 0.25f;
  att.yaw = 3.14159f;
  att.rollspeed = -1e-7f;
  att.pitchspeed = 1e7f;
  att.yawspeed = -2.5f;
  CHECK(round_trip(att).yaw == 3.14159f);

  LocalPositionNed pos;
  pos.time_boot_ms = 17;
  pos.x = 1;
  pos.y = -2;
  pos.z = -30.5f;
  pos.vx = 0.1f;
  pos.vy = 0.2f;
  pos.vz = -0.3f;
  CHECK(round_trip(pos).z == -30.5f);

  CommandLong cmd = set_message_interval_command(1, 2, 31, 50000.0f);
  cmd.param3 = 3;
  cmd.param4 = 4;
  cmd.param5 = 5;
  cmd.param6 = 6;
  cmd.param7 = -7;
  cmd.confirmation = 9;
  const CommandLong cmd_back = round_trip(cmd);
  CHECK(cmd_back.command == 511);
  CHECK(cmd_back.param7 == -7.0f);
  CHECK(cmd_back.target_component == 2);

  CommandAck ack;
  ack.command = 400;
  ack.result = 4;
  ack.progress = 100;
  ack.result_param2 = -5;
  ack.target_system = 7;
  ack.target_component = 8;
  const CommandAck ack_back = round_trip(ack);
  CHECK(ack_back.result_param2 == -5);
  CHECK(ack_back.target_component == 8);

  SetPositionTargetLocalNed set = velocity_setpoint_ned({1, 2, 3, 0.5f}, 99, 1, 1);
  set.x = 11;
  set.afz = -9.81f;
  set.yaw = 1.5f;
  const SetPositionTargetLocalNed set_back = round_trip(set);
  CHECK(set_back.afz == -9.81f);
  CHECK(set_back.coordinate_frame == kMavFrameLocalNed);
  CHECK(set_back.target_system == 1);

  PositionTargetLocalNed target;
  static_cast<PositionTargetFields&>(target) = set;
  target.coordinate_frame = kMavFrameBodyNed;
  const PositionTargetLocalNed target_back = round_trip(target);
  CHECK(target_back.type_mask == 1479);
  CHECK(target_back.coordinate_frame == kMavFrameBodyNed);
}

TEST_CASE("COMMAND_ACK without extension fields reads them as zero") {
  Sender sender;
  CommandAck ack;
  ack.command = 176;
  ack.result = 2;
  const std::vector<std::uint8_t> frame = encode_message(sender, ack);
  CHECK(frame[1] == 3);  // the extensions were all zero, so cut
  const std::vector<Frame> frames = parse_all(frame);
  REQUIRE(frames.size() == 1);
  const CommandAck back = *decode_as<CommandAck>(frames[0]);
  CHECK(back.command == 176);
  CHECK(std::string(mav_result_name(back.result)) == "DENIED");
  CHECK(back.progress == 0);
  CHECK(back.result_param2 == 0);
  CHECK(decode_as<Heartbeat>(frames[0]) == std::nullopt);
}

TEST_CASE("velocity + yaw rate in ENU/FLU becomes a NED setpoint PX4 accepts") {
  const SetPositionTargetLocalNed s = velocity_setpoint_ned({1.0f, 2.0f, 3.0f, 0.5f}, 1000, 1, 1);
  CHECK(s.vx == 2.0f);   // north
  CHECK(s.vy == 1.0f);   // east
  CHECK(s.vz == -3.0f);  // down
  CHECK(s.yaw_rate == -0.5f);
  CHECK(s.type_mask == 1479);
  CHECK((s.type_mask & (kIgnoreVx | kIgnoreVy | kIgnoreVz | kIgnoreYawRate)) == 0);
  CHECK(s.coordinate_frame == 1);
  CHECK(s.time_boot_ms == 1000);
}

TEST_CASE("PX4 custom_mode and commands") {
  const std::uint32_t offboard = px4_custom_mode({static_cast<std::uint8_t>(Px4MainMode::kOffboard), 0});
  CHECK(offboard == 0x60000);
  const std::uint32_t land = px4_custom_mode({4, static_cast<std::uint8_t>(Px4AutoSubMode::kLand)});
  CHECK(land == 0x06040000);
  CHECK(px4_mode(land).main_mode == 4);
  CHECK(px4_mode(land).sub_mode == 6);

  Heartbeat hb;
  hb.custom_mode = offboard;
  CHECK_FALSE(is_offboard(hb));  // custom mode not enabled in base_mode
  hb.base_mode = kModeFlagCustomModeEnabled | 0x80;
  CHECK(is_offboard(hb));
  hb.custom_mode = px4_custom_mode({3, 0});
  CHECK_FALSE(is_offboard(hb));

  const CommandLong mode = set_offboard_mode_command(1, 1);
  CHECK(mode.command == 176);
  CHECK(mode.param1 == 1.0f);
  CHECK(mode.param2 == 6.0f);
  CHECK(arm_command(1, 1, true).command == 400);
  CHECK(arm_command(1, 1, true).param1 == 1.0f);
  CHECK(arm_command(1, 1, false).param1 == 0.0f);
  const CommandLong interval = set_message_interval_command(1, 1, 32, 20000.0f);
  CHECK(interval.command == 511);
  CHECK(interval.param1 == 32.0f);
  CHECK(interval.param2 == 20000.0f);

  const Heartbeat companion = companion_heartbeat();
  CHECK(companion.type == 18);
  CHECK(companion.autopilot == 8);
  CHECK(companion.mavlink_version == 3);

  const char* names[] = {"ACCEPTED", "TEMPORARILY_REJECTED", "DENIED", "UNSUPPORTED", "FAILED", "IN_PROGRESS"};
  for (std::uint8_t r = 0; r < 6; ++r) CHECK(std::string(mav_result_name(r)) == names[r]);
  CHECK(std::string(mav_result_name(6)) == "UNKNOWN");
}

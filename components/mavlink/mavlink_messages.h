// The MAVLink messages the UAV bridge exchanges with PX4, as structs with
// encode (a full-length payload, for encode_frame) and decode (a frame's
// payload, already zero-padded by the parser). Layouts: formats.md.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "components/mavlink/mavlink_frame.h"

namespace flisp::mavlink {

struct Heartbeat {
  static constexpr std::uint32_t kId = 0;
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::uint8_t mavlink_version = 3;
  Payload encode() const;
  static Heartbeat decode(const Payload& payload);
};

struct Attitude {
  static constexpr std::uint32_t kId = 30;
  std::uint32_t time_boot_ms = 0;
  float roll = 0, pitch = 0, yaw = 0;                ///< rad, FRD body in NED
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  ///< rad/s
  Payload encode() const;
  static Attitude decode(const Payload& payload);
};

struct LocalPositionNed {
  static constexpr std::uint32_t kId = 32;
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;     ///< m, NED
  float vx = 0, vy = 0, vz = 0;  ///< m/s, NED
  Payload encode() const;
  static LocalPositionNed decode(const Payload& payload);
};

struct CommandLong {
  static constexpr std::uint32_t kId = 76;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;
  Payload encode() const;
  static CommandLong decode(const Payload& payload);
};

/// With its extension fields (0 when the sender had none: the parser pads).
struct CommandAck {
  static constexpr std::uint32_t kId = 77;
  std::uint16_t command = 0;
  std::uint8_t result = 0;  ///< MAV_RESULT (mav_result_name)
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  Payload encode() const;
  static CommandAck decode(const Payload& payload);
};

/// The fields SET_POSITION_TARGET_LOCAL_NED (84) and POSITION_TARGET_LOCAL_NED
/// (85) share.
struct PositionTargetFields {
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0, yaw_rate = 0;
  std::uint16_t type_mask = 0;  ///< 1 = ignore (kIgnore* in mavlink_px4.h)
  std::uint8_t coordinate_frame = 0;
};

struct SetPositionTargetLocalNed : PositionTargetFields {
  static constexpr std::uint32_t kId = 84;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  Payload encode() const;
  static SetPositionTargetLocalNed decode(const Payload& payload);
};

struct PositionTargetLocalNed : PositionTargetFields {
  static constexpr std::uint32_t kId = 85;
  Payload encode() const;
  static PositionTargetLocalNed decode(const Payload& payload);
};

/// A frame carrying `message`, from `sender` (its sequence number advances).
template <typename Message>
std::vector<std::uint8_t> encode_message(Sender& sender, const Message& message) {
  return encode_frame(sender, Message::kId, message.encode());
}

/// The frame's message if it is a `Message`.
template <typename Message>
std::optional<Message> decode_as(const Frame& frame) {
  if (frame.msgid != Message::kId) return std::nullopt;
  return Message::decode(frame.payload);
}

}  // namespace flisp::mavlink

// What PX4 expects of a companion computer (formats.md): type_mask bits, frames,
// PX4's custom_mode, the commands we send and MAV_RESULT names, and the setpoint
// conversion from this project's ENU / FLU into PX4's NED / FRD.
#pragma once

#include <cstdint>
#include <optional>

#include "components/mavlink/mavlink_messages.h"

namespace flisp::mavlink {

// POSITION_TARGET_TYPEMASK: a set bit means "ignore this field".
constexpr std::uint16_t kIgnoreX = 1, kIgnoreY = 2, kIgnoreZ = 4;
constexpr std::uint16_t kIgnoreVx = 8, kIgnoreVy = 16, kIgnoreVz = 32;
constexpr std::uint16_t kIgnoreAx = 64, kIgnoreAy = 128, kIgnoreAz = 256;
constexpr std::uint16_t kForceSetpoint = 512;
constexpr std::uint16_t kIgnoreYaw = 1024, kIgnoreYawRate = 2048;
/// Only velocity and yaw rate are used.
constexpr std::uint16_t kTypeMaskVelocityYawRate = kIgnoreX | kIgnoreY | kIgnoreZ | kIgnoreAx | kIgnoreAy | kIgnoreAz | kIgnoreYaw;
/// Only velocity and yaw are used.
constexpr std::uint16_t kTypeMaskVelocityYaw = kIgnoreX | kIgnoreY | kIgnoreZ | kIgnoreAx | kIgnoreAy | kIgnoreAz | kIgnoreYawRate;
static_assert(kTypeMaskVelocityYawRate == 1479 && kTypeMaskVelocityYaw == 2503, "formats.md's type_mask values");

constexpr std::uint8_t kMavFrameLocalNed = 1;
constexpr std::uint8_t kMavFrameBodyNed = 8;

constexpr std::uint16_t kCmdDoSetMode = 176;
constexpr std::uint16_t kCmdComponentArmDisarm = 400;
constexpr std::uint16_t kCmdSetMessageInterval = 511;

constexpr std::uint8_t kMavTypeOnboardController = 18;
constexpr std::uint8_t kMavAutopilotInvalid = 8;
/// MAV_MODE_FLAG_CUSTOM_MODE_ENABLED: base_mode bit saying custom_mode is meaningful.
constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;

/// PX4's main modes (px4_custom_mode.h) and the AUTO sub modes.
enum class Px4MainMode : std::uint8_t { kManual = 1, kAltctl = 2, kPosctl = 3, kAuto = 4, kAcro = 5, kOffboard = 6, kStabilized = 7 };
enum class Px4AutoSubMode : std::uint8_t { kNone = 0, kTakeoff = 2, kLoiter = 3, kRtl = 5, kLand = 6 };

struct Px4Mode {
  std::uint8_t main_mode = 0;
  std::uint8_t sub_mode = 0;
};
/// custom_mode = main_mode << 16 | sub_mode << 24 (OFFBOARD: 0x60000).
std::uint32_t px4_custom_mode(Px4Mode mode);
Px4Mode px4_mode(std::uint32_t custom_mode);
/// A HEARTBEAT from PX4 says it is in OFFBOARD (custom mode enabled, main mode 6).
bool is_offboard(const Heartbeat& heartbeat);

/// MAV_RESULT 0..5 by name ("ACCEPTED", "TEMPORARILY_REJECTED", "DENIED",
/// "UNSUPPORTED", "FAILED", "IN_PROGRESS"); "UNKNOWN" otherwise.
const char* mav_result_name(std::uint8_t result);

/// MAV_CMD_DO_SET_MODE to OFFBOARD (param1 1: custom mode, param2 6).
CommandLong set_offboard_mode_command(std::uint8_t target_system, std::uint8_t target_component);
/// MAV_CMD_COMPONENT_ARM_DISARM (param1 1 arm, 0 disarm).
CommandLong arm_command(std::uint8_t target_system, std::uint8_t target_component, bool arm);
/// MAV_CMD_SET_MESSAGE_INTERVAL: `message_id` every `interval_us` (-1 stops it).
CommandLong set_message_interval_command(std::uint8_t target_system, std::uint8_t target_component,
                                         std::uint32_t message_id, float interval_us);

/// The companion computer's 1 Hz HEARTBEAT (onboard controller, autopilot invalid).
Heartbeat companion_heartbeat();

/// A velocity in ENU (m/s) and a yaw rate about FLU's up axis (rad/s,
/// counter-clockwise positive), as this project gives them.
struct VelocityYawRateEnu {
  float ve = 0, vn = 0, vu = 0;
  float yaw_rate = 0;
};
/// The same setpoint for PX4: MAV_FRAME_LOCAL_NED, type_mask 1479,
/// vx_ned = vn, vy_ned = ve, vz_ned = -vu, yaw_rate negated.
SetPositionTargetLocalNed velocity_setpoint_ned(const VelocityYawRateEnu& setpoint, std::uint32_t time_boot_ms,
                                                std::uint8_t target_system, std::uint8_t target_component);

}  // namespace flisp::mavlink

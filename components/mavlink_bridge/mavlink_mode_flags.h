// HEARTBEAT values of common.xml beyond those in components/mavlink/mavlink_px4.h
// that both ends of the bridge need: the base_mode flags (MAV_MODE_FLAG), the
// system status (MAV_STATE) and the vehicle's type and autopilot.
#pragma once

#include <cstdint>

namespace flisp::mavlink {

// MAV_MODE_FLAG bits of HEARTBEAT.base_mode (kModeFlagCustomModeEnabled = 1 is in mavlink_px4.h).
constexpr std::uint8_t kModeFlagAutoEnabled = 4;
constexpr std::uint8_t kModeFlagGuidedEnabled = 8;
constexpr std::uint8_t kModeFlagStabilizeEnabled = 16;
constexpr std::uint8_t kModeFlagSafetyArmed = 128;

// MAV_STATE (HEARTBEAT.system_status).
constexpr std::uint8_t kMavStateStandby = 3;
constexpr std::uint8_t kMavStateActive = 4;

constexpr std::uint8_t kMavTypeQuadrotor = 2;
constexpr std::uint8_t kMavAutopilotPx4 = 12;

/// MAV_STATE by name ("STANDBY", "ACTIVE", ...; "UNKNOWN" beyond POWEROFF 7 or for 0).
inline const char* mav_state_name(std::uint8_t state) {
  static const char* const kNames[] = {"UNINIT", "BOOT", "CALIBRATING", "STANDBY", "ACTIVE", "CRITICAL", "EMERGENCY", "POWEROFF"};
  return state < 8 ? kNames[state] : "UNKNOWN";
}

}  // namespace flisp::mavlink

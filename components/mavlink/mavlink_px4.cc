#include "components/mavlink/mavlink_px4.h"

namespace flisp::mavlink {

std::uint32_t px4_custom_mode(Px4Mode mode) {
  return (static_cast<std::uint32_t>(mode.main_mode) << 16) | (static_cast<std::uint32_t>(mode.sub_mode) << 24);
}

Px4Mode px4_mode(std::uint32_t custom_mode) {
  return Px4Mode{static_cast<std::uint8_t>(custom_mode >> 16), static_cast<std::uint8_t>(custom_mode >> 24)};
}

bool is_offboard(const Heartbeat& heartbeat) {
  return (heartbeat.base_mode & kModeFlagCustomModeEnabled) != 0 &&
         px4_mode(heartbeat.custom_mode).main_mode == static_cast<std::uint8_t>(Px4MainMode::kOffboard);
}

const char* mav_result_name(std::uint8_t result) {
  switch (result) {
    case 0: return "ACCEPTED";
    case 1: return "TEMPORARILY_REJECTED";
    case 2: return "DENIED";
    case 3: return "UNSUPPORTED";
    case 4: return "FAILED";
    case 5: return "IN_PROGRESS";
    default: return "UNKNOWN";
  }
}

namespace {

CommandLong command(std::uint16_t id, std::uint8_t target_system, std::uint8_t target_component) {
  CommandLong c;
  c.command = id;
  c.target_system = target_system;
  c.target_component = target_component;
  return c;
}

}  // namespace

CommandLong set_offboard_mode_command(std::uint8_t target_system, std::uint8_t target_component) {
  CommandLong c = command(kCmdDoSetMode, target_system, target_component);
  c.param1 = kModeFlagCustomModeEnabled;
  c.param2 = static_cast<float>(Px4MainMode::kOffboard);
  return c;
}

CommandLong arm_command(std::uint8_t target_system, std::uint8_t target_component, bool arm) {
  CommandLong c = command(kCmdComponentArmDisarm, target_system, target_component);
  c.param1 = arm ? 1.0f : 0.0f;
  return c;
}

CommandLong set_message_interval_command(std::uint8_t target_system, std::uint8_t target_component,
                                         std::uint32_t message_id, float interval_us) {
  CommandLong c = command(kCmdSetMessageInterval, target_system, target_component);
  c.param1 = static_cast<float>(message_id);
  c.param2 = interval_us;
  return c;
}

Heartbeat companion_heartbeat() {
  Heartbeat h;
  h.type = kMavTypeOnboardController;
  h.autopilot = kMavAutopilotInvalid;
  return h;
}

SetPositionTargetLocalNed velocity_setpoint_ned(const VelocityYawRateEnu& setpoint, std::uint32_t time_boot_ms,
                                                std::uint8_t target_system, std::uint8_t target_component) {
  SetPositionTargetLocalNed s;
  s.time_boot_ms = time_boot_ms;
  s.target_system = target_system;
  s.target_component = target_component;
  s.coordinate_frame = kMavFrameLocalNed;
  s.type_mask = kTypeMaskVelocityYawRate;
  s.vx = setpoint.vn;
  s.vy = setpoint.ve;
  s.vz = -setpoint.vu;
  s.yaw_rate = -setpoint.yaw_rate;  // counter-clockwise about up = clockwise about down
  return s;
}

}  // namespace flisp::mavlink

#include "components/sim_px4/px4_offboard_emulator.h"

#include <algorithm>
#include <cmath>

#include "components/mavlink_bridge/mavlink_mode_flags.h"

namespace flisp::sim {

namespace {

using namespace flisp::mavlink;

constexpr Px4Mode kOffboard{static_cast<std::uint8_t>(Px4MainMode::kOffboard), 0};
constexpr Px4Mode kLoiter{static_cast<std::uint8_t>(Px4MainMode::kAuto), static_cast<std::uint8_t>(Px4AutoSubMode::kLoiter)};
constexpr Px4Mode kPosctl{static_cast<std::uint8_t>(Px4MainMode::kPosctl), 0};

constexpr double kPi = 3.14159265358979323846;

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

bool finite(std::initializer_list<float> values) {
  for (const float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

Px4OffboardEmulator::Px4OffboardEmulator(const Px4EmulatorParams& params, double now_s)
    : params_(params),
      sender_{params.sysid, params.compid, 0},
      boot_s_(now_s),
      next_heartbeat_s_(now_s),
      next_telemetry_s_(now_s),
      armed_(params.armed_at_start),
      mode_(kLoiter) {}

void Px4OffboardEmulator::set_truth(const VehicleTruth& truth) {
  if (!truth_) {
    for (int i = 0; i < 3; ++i) origin_enu_[i] = truth.position[i];
  }
  truth_ = truth;
}

bool Px4OffboardEmulator::offboard() const { return mode_.main_mode == kOffboard.main_mode; }

std::string Px4OffboardEmulator::mode_name() const {
  switch (static_cast<Px4MainMode>(mode_.main_mode)) {
    case Px4MainMode::kOffboard: return "OFFBOARD";
    case Px4MainMode::kPosctl: return "POSCTL";
    case Px4MainMode::kAuto: return mode_.sub_mode == kLoiter.sub_mode ? "AUTO LOITER" : "AUTO";
    default: return "main mode " + std::to_string(mode_.main_mode);
  }
}

void Px4OffboardEmulator::set_mode(Px4Mode mode) {
  mode_ = mode;
  if (!offboard()) have_command_ = false;  // entering OFFBOARD again needs a fresh setpoint
}

void Px4OffboardEmulator::handle(const Frame& frame, double now_s) {
  if (const auto command = decode_as<CommandLong>(frame)) {
    if (command->target_system != 0 && command->target_system != params_.sysid) {
      ++counters_.not_for_us;
      return;
    }
    ++counters_.commands;
    on_command(*command, frame.sysid, frame.compid, now_s);
    return;
  }
  if (const auto setpoint = decode_as<SetPositionTargetLocalNed>(frame)) {
    if (setpoint->target_system != 0 && setpoint->target_system != params_.sysid) {
      ++counters_.not_for_us;
      return;
    }
    on_setpoint(*setpoint, now_s);
    return;
  }
  if (const auto heartbeat = decode_as<Heartbeat>(frame)) {
    if (heartbeat->type == kMavTypeOnboardController) ++counters_.companion_heartbeats;
  }
}

// The ACK goes to whoever asked: PX4 puts the command's sender into target_*.
void Px4OffboardEmulator::on_command(const CommandLong& command, std::uint8_t to_system, std::uint8_t to_component,
                                     double now_s) {
  if (command.command == kCmdComponentArmDisarm) {
    const bool arm = command.param1 > 0.5f;
    if (arm == armed_) {
      acknowledge(command.command, 2 /* DENIED: nothing to change */, to_system, to_component);
      return;
    }
    armed_ = arm;
    acknowledge(command.command, 0, to_system, to_component);
    return;
  }
  if (command.command == kCmdDoSetMode) {
    if (!(static_cast<std::uint32_t>(command.param1) & kModeFlagCustomModeEnabled) || !std::isfinite(command.param2)) {
      acknowledge(command.command, 2, to_system, to_component);  // only custom modes are PX4's
      return;
    }
    const auto main = static_cast<std::uint8_t>(command.param2);
    const auto sub = std::isfinite(command.param3) ? static_cast<std::uint8_t>(command.param3) : std::uint8_t{0};
    if (main == kOffboard.main_mode) {
      const bool streaming = last_setpoint_s_ && now_s - *last_setpoint_s_ <= params_.stream_timeout_s;
      if (!streaming) {
        acknowledge(command.command, 1 /* TEMPORARILY_REJECTED */, to_system, to_component);
        return;
      }
      set_mode(kOffboard);
    } else if (main == kPosctl.main_mode) {
      set_mode(kPosctl);
    } else if (main == kLoiter.main_mode && (sub == kLoiter.sub_mode || sub == 0)) {
      set_mode(kLoiter);
    } else {
      acknowledge(command.command, 2, to_system, to_component);
      return;
    }
    acknowledge(command.command, 0, to_system, to_component);
    return;
  }
  acknowledge(command.command, 3 /* UNSUPPORTED */, to_system, to_component);
}

void Px4OffboardEmulator::on_setpoint(const SetPositionTargetLocalNed& s, double now_s) {
  const auto refuse = [this](std::string why) {
    ++counters_.setpoints_refused;
    last_refusal_ = std::move(why);
  };
  if (s.coordinate_frame != kMavFrameLocalNed && s.coordinate_frame != kMavFrameBodyNed) {
    refuse("coordinate_frame " + std::to_string(s.coordinate_frame) + " (only LOCAL_NED 1 and BODY_NED 8)");
    return;
  }
  constexpr std::uint16_t kVelocity = kIgnoreVx | kIgnoreVy | kIgnoreVz;
  constexpr std::uint16_t kPosition = kIgnoreX | kIgnoreY | kIgnoreZ;
  constexpr std::uint16_t kAcceleration = kIgnoreAx | kIgnoreAy | kIgnoreAz;
  if ((s.type_mask & kVelocity) != 0 || (s.type_mask & kPosition) != kPosition ||
      (s.type_mask & kAcceleration) != kAcceleration) {
    refuse("type_mask " + std::to_string(s.type_mask) + ": the emulator flies velocity setpoints only");
    return;
  }
  const bool use_yaw = (s.type_mask & kIgnoreYaw) == 0;
  const bool use_yaw_rate = (s.type_mask & kIgnoreYawRate) == 0;
  if (!finite({s.vx, s.vy, s.vz}) || (use_yaw && !std::isfinite(s.yaw)) ||
      (use_yaw_rate && !std::isfinite(s.yaw_rate))) {
    refuse("non-finite velocity, yaw or yaw rate");
    return;
  }
  double north = s.vx, east = s.vy;
  if (s.coordinate_frame == kMavFrameBodyNed) {
    // BODY_NED velocities are turned by the heading only (PX4's offboard mode).
    const double yaw_ned = truth_ ? wrap_angle(kPi / 2 - truth_->yaw) : 0.0;
    north = std::cos(yaw_ned) * s.vx - std::sin(yaw_ned) * s.vy;
    east = std::sin(yaw_ned) * s.vx + std::cos(yaw_ned) * s.vy;
  }
  command_enu_[0] = east;
  command_enu_[1] = north;
  command_enu_[2] = -s.vz;
  command_yaw_ned_.reset();
  command_yaw_rate_ = 0.0;
  if (use_yaw) {
    command_yaw_ned_ = s.yaw;
  } else if (use_yaw_rate) {
    command_yaw_rate_ = -s.yaw_rate;  // NED yaw rate is clockwise
  }
  have_command_ = true;
  last_setpoint_s_ = now_s;
  ++counters_.setpoints_used;
}

void Px4OffboardEmulator::acknowledge(std::uint16_t command, std::uint8_t result, std::uint8_t to_system,
                                      std::uint8_t to_component) {
  CommandAck ack;
  ack.command = command;
  ack.result = result;
  ack.target_system = to_system;
  ack.target_component = to_component;
  queue(ack);
}

void Px4OffboardEmulator::tick(double now_s) {
  if (offboard() && (!last_setpoint_s_ || now_s - *last_setpoint_s_ > params_.offboard_loss_timeout_s)) {
    // COM_OF_LOSS_T: PX4's failsafe, here the hold of AUTO LOITER.
    ++counters_.offboard_losses;
    set_mode(kLoiter);
  }
  if (now_s >= next_heartbeat_s_) {
    send_heartbeat();
    next_heartbeat_s_ = std::max(next_heartbeat_s_ + params_.heartbeat_period_s, now_s);
  }
  if (truth_ && now_s >= next_telemetry_s_) {
    send_telemetry(now_s);
    next_telemetry_s_ = std::max(next_telemetry_s_ + params_.telemetry_period_s, now_s);
  }
}

void Px4OffboardEmulator::send_heartbeat() {
  Heartbeat hb;
  hb.type = kMavTypeQuadrotor;
  hb.autopilot = kMavAutopilotPx4;
  hb.custom_mode = custom_mode();
  hb.base_mode = kModeFlagCustomModeEnabled | kModeFlagStabilizeEnabled;
  if (armed_) hb.base_mode |= kModeFlagSafetyArmed;
  if (offboard()) hb.base_mode |= kModeFlagGuidedEnabled;
  if (mode_.main_mode == kLoiter.main_mode) hb.base_mode |= kModeFlagAutoEnabled | kModeFlagGuidedEnabled;
  hb.system_status = armed_ ? kMavStateActive : kMavStateStandby;
  queue(hb);
}

std::uint32_t Px4OffboardEmulator::time_boot_ms(double now_s) const {
  return static_cast<std::uint32_t>(std::max(0.0, now_s - boot_s_) * 1000.0);
}

void Px4OffboardEmulator::send_telemetry(double now_s) {
  const VehicleTruth& t = *truth_;
  LocalPositionNed position;
  position.time_boot_ms = time_boot_ms(now_s);
  position.x = static_cast<float>(t.position[1] - origin_enu_[1]);
  position.y = static_cast<float>(t.position[0] - origin_enu_[0]);
  position.z = static_cast<float>(-(t.position[2] - origin_enu_[2]));
  position.vx = static_cast<float>(t.velocity[1]);
  position.vy = static_cast<float>(t.velocity[0]);
  position.vz = static_cast<float>(-t.velocity[2]);
  queue(position);
  Attitude attitude;
  attitude.time_boot_ms = position.time_boot_ms;
  // FLU in ENU -> FRD in NED: roll stays, pitch and yaw change sign, yaw from north.
  attitude.roll = static_cast<float>(t.roll);
  attitude.pitch = static_cast<float>(-t.pitch);
  attitude.yaw = static_cast<float>(wrap_angle(kPi / 2 - t.yaw));
  attitude.rollspeed = static_cast<float>(t.body_rates[0]);
  attitude.pitchspeed = static_cast<float>(-t.body_rates[1]);
  attitude.yawspeed = static_cast<float>(-t.body_rates[2]);
  queue(attitude);
}

std::vector<std::vector<std::uint8_t>> Px4OffboardEmulator::take_outgoing() {
  std::vector<std::vector<std::uint8_t>> out;
  out.swap(outgoing_);
  return out;
}

VelocityCommand Px4OffboardEmulator::command() const {
  VelocityCommand c;
  if (!armed_) {
    c.reason = "not armed";
  } else if (!offboard()) {
    c.reason = "mode " + mode_name();
  } else if (!have_command_) {
    c.reason = "OFFBOARD without a setpoint";
  } else {
    c.hold = false;
    for (int i = 0; i < 3; ++i) c.velocity_enu[i] = command_enu_[i];
    c.yaw_rate = command_yaw_rate_;
    if (command_yaw_ned_ && truth_) {
      const double yaw_ned = wrap_angle(kPi / 2 - truth_->yaw);
      c.yaw_rate = -params_.yaw_gain_per_s * wrap_angle(*command_yaw_ned_ - yaw_ned);
    }
  }
  return c;
}

}  // namespace flisp::sim

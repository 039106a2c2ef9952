#include "components/mavlink_bridge/mavlink_bridge.h"

#include <algorithm>
#include <cctype>

#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"

namespace flisp::mavlink_bridge {

using namespace flisp::mavlink;

const char* order_name(OperatorOrder order) {
  switch (order) {
    case OperatorOrder::kArm: return "ARM";
    case OperatorOrder::kDisarm: return "DISARM";
    case OperatorOrder::kHold: return "HOLD";
    case OperatorOrder::kResume: return "RESUME";
    case OperatorOrder::kEnterOffboard: return "ENTER_OFFBOARD";
  }
  return "?";
}

namespace {

// "track stale (0.35 s old, ...)" -> "track stale ( s old, ...)": the same
// reason with other numbers is not a new refusal.
std::string without_numbers(const std::string& reason) {
  std::string key;
  for (const char c : reason) {
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.' && c != '-') key += c;
  }
  return key;
}

std::string command_name(std::uint16_t command) {
  if (command == kCmdDoSetMode) return "DO_SET_MODE (176)";
  if (command == kCmdComponentArmDisarm) return "COMPONENT_ARM_DISARM (400)";
  return "command " + std::to_string(command);
}

}  // namespace

SetPositionTargetLocalNed body_velocity_setpoint(const LimitedSetpoint& setpoint, std::uint32_t time_boot_ms,
                                                 std::uint8_t target_system, std::uint8_t target_component) {
  SetPositionTargetLocalNed s;
  s.time_boot_ms = time_boot_ms;
  s.vx = static_cast<float>(setpoint.velocity.x());
  s.vy = static_cast<float>(-setpoint.velocity.y());
  s.vz = static_cast<float>(-setpoint.velocity.z());
  s.yaw_rate = static_cast<float>(-setpoint.yaw_rate);
  s.type_mask = kTypeMaskVelocityYawRate;
  s.coordinate_frame = kMavFrameBodyNed;
  s.target_system = target_system;
  s.target_component = target_component;
  return s;
}

MavlinkBridge::MavlinkBridge(const BridgeParams& params, double now_s)
    : params_(params),
      start_s_(now_s),
      sender_{params.sysid, params.compid, 0},
      sequencer_(params.sequencer),
      gate_(params.safety),
      limiter_(params.limits),
      link_(params.link_timeout_s) {
  decision_.reason = "not started";
}

std::uint32_t MavlinkBridge::time_boot_ms(double now_s) const {
  return static_cast<std::uint32_t>(std::max(0.0, now_s - start_s_) * 1000.0);
}

void MavlinkBridge::handle(const Frame& frame, double now_s) {
  if (frame.sysid != params_.vehicle_sysid || frame.compid != params_.vehicle_compid) {
    ++counters_.frames_ignored;  // a ground station, a camera, ourselves echoed
    return;
  }
  ++counters_.frames_received;
  if (const auto hb = decode_as<Heartbeat>(frame)) {
    if (hb->type == kMavTypeOnboardController) return;  // another companion on the same ids
    vehicle_.heartbeat = *hb;
    link_.on_heartbeat(now_s);
    sequencer_.on_heartbeat(*hb, now_s);
  } else if (const auto position = decode_as<LocalPositionNed>(frame)) {
    vehicle_.position = *position;
    vehicle_.position_s = now_s;
  } else if (const auto attitude = decode_as<Attitude>(frame)) {
    vehicle_.attitude = *attitude;
    vehicle_.attitude_s = now_s;
  } else if (const auto ack = decode_as<CommandAck>(frame)) {
    vehicle_.ack = *ack;
    vehicle_.ack_s = now_s;
    event(ack->result != 0, "COMMAND_ACK " + command_name(ack->command) + ": " + mav_result_name(ack->result));
    sequencer_.on_ack(*ack, now_s);
  }
  if (auto outcome = sequencer_.take_arm_outcome()) event(outcome->find("ACCEPTED") == std::string::npos, *outcome);
  note_phase();
}

void MavlinkBridge::operator_order(OperatorOrder order, const std::string& reason) {
  event(false, std::string("operator ") + order_name(order) + (reason.empty() ? "" : ": " + reason));
  switch (order) {
    case OperatorOrder::kArm:
    case OperatorOrder::kDisarm:
      operator_armed_ = order == OperatorOrder::kArm;
      sequencer_.request_arm(operator_armed_);
      break;
    case OperatorOrder::kHold:
      inputs_.operator_hold = reason.empty() ? std::string("(no reason given)") : reason;
      break;
    case OperatorOrder::kResume:
      inputs_.operator_hold.reset();
      if (sequencer_.phase() == OffboardPhase::kLeftOffboard) sequencer_.request_offboard();
      break;
    case OperatorOrder::kEnterOffboard:
      sequencer_.request_offboard();
      break;
  }
}

std::vector<std::uint8_t> MavlinkBridge::heartbeat() { return encode_message(sender_, companion_heartbeat()); }

void MavlinkBridge::update_link(double now_s) {
  if (link_.update(now_s)) sequencer_.on_link_lost(now_s);
  if (auto change = link_.take_change()) event(!link_.alive(), *change);
  note_phase();
}

std::vector<std::vector<std::uint8_t>> MavlinkBridge::stream(double now_s) {
  update_link(now_s);
  std::vector<std::vector<std::uint8_t>> frames;
  const SafetyDecision decision = gate_.evaluate(inputs_, now_s);
  note_decision(decision);
  if (decision.hold) {
    limiter_.hold(now_s);
    last_sent_ = LimitedSetpoint{};
    ++counters_.holds_sent;
  } else {
    last_sent_ = limiter_.limit(inputs_.setpoint->velocity, inputs_.setpoint->yaw_rate, now_s);
    counters_.speed_limited += last_sent_.speed_limited;
    counters_.accel_limited += last_sent_.accel_limited;
    if (last_sent_.speed_limited != was_speed_limited_) {
      event(last_sent_.speed_limited, last_sent_.speed_limited ? "setpoints cut to the speed limits" : "setpoints within the speed limits");
      was_speed_limited_ = last_sent_.speed_limited;
    }
  }
  frames.push_back(encode_message(sender_, body_velocity_setpoint(last_sent_, time_boot_ms(now_s), params_.vehicle_sysid,
                                                                  params_.vehicle_compid)));
  ++counters_.setpoints_sent;
  for (const CommandLong& command : sequencer_.tick(now_s)) {
    event(false, "sending " + command_name(command.command) + (command.confirmation > 0 ? " again" : ""));
    frames.push_back(encode_message(sender_, command));
  }
  if (auto outcome = sequencer_.take_arm_outcome()) event(true, *outcome);
  note_phase();
  return frames;
}

void MavlinkBridge::note_decision(const SafetyDecision& decision) {
  const std::string key = decision.hold ? without_numbers(decision.reason) : std::string();
  if (key != decision_key_) {
    if (decision.hold) {
      ++counters_.refusals;
      event(true, "hold: " + decision.reason);
    } else {
      event(false, "setpoints pass the safety checks again");
    }
    decision_key_ = key;
  }
  decision_ = decision;
}

void MavlinkBridge::note_phase() {
  if (sequencer_.phase() == logged_phase_ && sequencer_.phase_reason() == logged_phase_reason_) return;
  logged_phase_ = sequencer_.phase();
  logged_phase_reason_ = sequencer_.phase_reason();
  const bool bad = logged_phase_ == OffboardPhase::kLeftOffboard || logged_phase_ == OffboardPhase::kRetryWait ||
                   (logged_phase_ == OffboardPhase::kNoVehicle && !logged_phase_reason_.empty());
  event(bad, std::string("offboard phase ") + phase_name(logged_phase_) +
                 (logged_phase_reason_.empty() ? "" : ": " + logged_phase_reason_));
}

std::vector<BridgeEvent> MavlinkBridge::take_events() {
  std::vector<BridgeEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace flisp::mavlink_bridge

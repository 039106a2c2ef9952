// The UAV command bridge without DDS or sockets (docs/components/mavlink_bridge.md):
// frames from the vehicle in (HEARTBEAT, LOCAL_POSITION_NED, ATTITUDE,
// COMMAND_ACK), the follower's setpoint and the safety inputs set by the
// caller, and on each stream() tick one SET_POSITION_TARGET_LOCAL_NED (the
// setpoint through the safety gate and the limits, or a hold: zero velocity)
// plus the commands of the offboard sequence that are due. heartbeat() gives
// the companion's HEARTBEAT (call it at 1 Hz). The caller owns the link
// (mavlink_udp_link.h) and the clock.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_frame.h"
#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink_bridge/link_monitor.h"
#include "components/mavlink_bridge/offboard_sequencer.h"
#include "components/mavlink_bridge/safety_gate.h"
#include "components/mavlink_bridge/setpoint_limiter.h"

namespace flisp::mavlink_bridge {

struct BridgeParams {
  std::uint8_t sysid = 1;     ///< ours: a companion shares the vehicle's system id
  std::uint8_t compid = 191;  ///< MAV_COMP_ID_ONBOARD_COMPUTER
  std::uint8_t vehicle_sysid = 1;
  std::uint8_t vehicle_compid = 1;  ///< MAV_COMP_ID_AUTOPILOT1
  double link_timeout_s = 3.0;
  SequencerParams sequencer;
  SafetyParams safety;
  LimitParams limits;
};

enum class OperatorOrder { kArm, kDisarm, kHold, kResume, kEnterOffboard };
const char* order_name(OperatorOrder order);

/// What the vehicle said last, with when (the caller's clock).
struct VehicleView {
  std::optional<mavlink::Heartbeat> heartbeat;
  std::optional<mavlink::LocalPositionNed> position;
  double position_s = 0;
  std::optional<mavlink::Attitude> attitude;
  double attitude_s = 0;
  std::optional<mavlink::CommandAck> ack;
  double ack_s = 0;
};

struct BridgeCounters {
  std::uint64_t setpoints_sent = 0;
  std::uint64_t holds_sent = 0;
  std::uint64_t refusals = 0;       ///< changes into a hold, or from one hold reason to another
  std::uint64_t speed_limited = 0;
  std::uint64_t accel_limited = 0;
  std::uint64_t frames_received = 0;  ///< from the vehicle
  std::uint64_t frames_ignored = 0;   ///< from other systems or components
};

/// A line for the log: something changed.
struct BridgeEvent {
  bool warning = false;
  std::string text;
};

class MavlinkBridge {
 public:
  MavlinkBridge(const BridgeParams& params, double now_s);

  /// One frame from the link.
  void handle(const mavlink::Frame& frame, double now_s);
  /// The follower's setpoint and the safety inputs; set them as they come.
  SafetyInputs& inputs() { return inputs_; }
  /// An operator's order (HOLD keeps `reason` as the hold's reason).
  void operator_order(OperatorOrder order, const std::string& reason);

  /// The companion's HEARTBEAT frame.
  std::vector<std::uint8_t> heartbeat();
  /// One streaming tick: frames to send now (the setpoint first).
  std::vector<std::vector<std::uint8_t>> stream(double now_s);
  /// Link timeout and sequencer without streaming (e.g. between stream ticks).
  void update_link(double now_s);

  const SafetyDecision& decision() const { return decision_; }
  /// What was sent last (FLU; zero for a hold).
  const LimitedSetpoint& last_setpoint() const { return last_sent_; }
  const OffboardSequencer& sequencer() const { return sequencer_; }
  const LinkMonitor& link() const { return link_; }
  const VehicleView& vehicle() const { return vehicle_; }
  const BridgeCounters& counters() const { return counters_; }
  bool operator_armed() const { return operator_armed_; }
  /// Lines to log since the last call: hold reasons (once per change), phase
  /// and link changes, ACKs, operator orders.
  std::vector<BridgeEvent> take_events();

 private:
  void note_decision(const SafetyDecision& decision);
  void note_phase();
  void event(bool warning, std::string text) { events_.push_back({warning, std::move(text)}); }
  std::uint32_t time_boot_ms(double now_s) const;

  BridgeParams params_;
  double start_s_;
  mavlink::Sender sender_;
  OffboardSequencer sequencer_;
  SafetyGate gate_;
  SetpointLimiter limiter_;
  LinkMonitor link_;
  SafetyInputs inputs_;
  VehicleView vehicle_;
  SafetyDecision decision_;
  std::string decision_key_;  // the reason without its numbers: a change of it is logged
  LimitedSetpoint last_sent_;
  bool was_speed_limited_ = false;
  bool operator_armed_ = false;
  OffboardPhase logged_phase_ = OffboardPhase::kNoVehicle;
  std::string logged_phase_reason_;
  BridgeCounters counters_;
  std::vector<BridgeEvent> events_;
};

/// The setpoint as PX4 takes it: MAV_FRAME_BODY_NED (velocity turned by the
/// heading only), type_mask 1479; FLU -> FRD: vy, vz and the yaw rate negated.
mavlink::SetPositionTargetLocalNed body_velocity_setpoint(const LimitedSetpoint& setpoint, std::uint32_t time_boot_ms,
                                                           std::uint8_t target_system, std::uint8_t target_component);

}  // namespace flisp::mavlink_bridge

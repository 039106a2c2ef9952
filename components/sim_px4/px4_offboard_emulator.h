// The part of PX4 an offboard companion talks to, for the simulator: PX4's
// offboard state machine behind MAVLink 2 (docs/components/sim_px4.md).
//
//  - HEARTBEAT every heartbeat_period_s from sysid/compid (type quadrotor,
//    autopilot PX4): base_mode with custom-mode-enabled and the armed flag,
//    custom_mode from mavlink_px4.h (px4_custom_mode).
//  - COMMAND_LONG for us (target_system ours or 0): DO_SET_MODE (176) to
//    OFFBOARD is ACCEPTED only while setpoints stream (the newest younger than
//    stream_timeout_s), else TEMPORARILY_REJECTED, as PX4 refuses to switch
//    without them; to POSCTL or AUTO (LOITER) ACCEPTED; other modes DENIED.
//    ARM/DISARM (400) ACCEPTED (DENIED when already in that state);
//    anything else UNSUPPORTED.
//  - SET_POSITION_TARGET_LOCAL_NED for us, MAV_FRAME_LOCAL_NED or
//    MAV_FRAME_BODY_NED, velocity used (type_mask), finite: the newest is the
//    velocity command while OFFBOARD and armed. Others are refused and counted.
//  - No setpoint for offboard_loss_timeout_s (COM_OF_LOSS_T) in OFFBOARD: PX4
//    leaves OFFBOARD for AUTO LOITER (hold).
//  - LOCAL_POSITION_NED and ATTITUDE every telemetry_period_s, NED with the
//    origin where the vehicle was at its first state (as PX4's EKF origin).
//
// Time is the caller's (seconds, any epoch, never decreasing): the component
// passes its clock, so simulated time works. No sockets: frames in, frames out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_frame.h"
#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink/mavlink_px4.h"

namespace flisp::sim {

struct Px4EmulatorParams {
  std::uint8_t sysid = 1;
  std::uint8_t compid = 1;
  double heartbeat_period_s = 1.0;
  double telemetry_period_s = 0.02;        ///< LOCAL_POSITION_NED and ATTITUDE, 50 Hz
  double offboard_loss_timeout_s = 1.0;    ///< COM_OF_LOSS_T
  double stream_timeout_s = 0.5;           ///< a stream of at least 2 Hz allows OFFBOARD
  double yaw_gain_per_s = 1.0;             ///< yaw setpoints (type_mask 2503): yaw rate per radian of error
  bool armed_at_start = false;             ///< e.g. armed by the safety pilot before the companion takes over
};

/// The vehicle as the simulator knows it, ENU world / FLU body.
struct VehicleTruth {
  double position[3] = {0, 0, 0};  ///< ENU [m]
  double velocity[3] = {0, 0, 0};  ///< ENU [m/s]
  double roll = 0, pitch = 0, yaw = 0;  ///< FLU body in ENU (yaw from east, CCW) [rad]
  double body_rates[3] = {0, 0, 0};     ///< FLU [rad/s]
};

/// What the vehicle is told to do, ENU / FLU.
struct VelocityCommand {
  bool hold = true;
  std::string reason;                      ///< why it holds ("not armed", "mode AUTO LOITER", ...)
  double velocity_enu[3] = {0, 0, 0};      ///< [m/s]
  double yaw_rate = 0;                     ///< about up, CCW [rad/s]
};

/// Why an incoming frame was not acted on.
struct Px4EmulatorCounters {
  std::uint64_t setpoints_used = 0;
  std::uint64_t setpoints_refused = 0;     ///< unsupported frame or type_mask, non-finite values
  std::uint64_t commands = 0;
  std::uint64_t not_for_us = 0;            ///< target_system another vehicle's
  std::uint64_t companion_heartbeats = 0;
  std::uint64_t offboard_losses = 0;       ///< times COM_OF_LOSS_T fired
};

class Px4OffboardEmulator {
 public:
  explicit Px4OffboardEmulator(const Px4EmulatorParams& params, double now_s);

  /// The vehicle's state; the first one sets the NED origin.
  void set_truth(const VehicleTruth& truth);
  /// One frame received.
  void handle(const mavlink::Frame& frame, double now_s);
  /// Advances the state machine (offboard loss) and queues what is due
  /// (HEARTBEAT, telemetry once a truth has been set).
  void tick(double now_s);
  /// Frames queued since the last call, each a datagram of its own.
  std::vector<std::vector<std::uint8_t>> take_outgoing();

  /// The velocity command now (hold unless OFFBOARD, armed, and a setpoint used).
  VelocityCommand command() const;

  bool armed() const { return armed_; }
  bool offboard() const;
  std::uint32_t custom_mode() const { return mavlink::px4_custom_mode(mode_); }
  /// "OFFBOARD", "AUTO LOITER", "POSCTL", ...
  std::string mode_name() const;
  const Px4EmulatorCounters& counters() const { return counters_; }
  /// The reason the newest refused setpoint was refused ("" if none).
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  void on_command(const mavlink::CommandLong& command, std::uint8_t to_system, std::uint8_t to_component,
                  double now_s);
  void on_setpoint(const mavlink::SetPositionTargetLocalNed& setpoint, double now_s);
  void acknowledge(std::uint16_t command, std::uint8_t result, std::uint8_t to_system, std::uint8_t to_component);
  void send_heartbeat();
  void send_telemetry(double now_s);
  void set_mode(mavlink::Px4Mode mode);
  std::uint32_t time_boot_ms(double now_s) const;
  template <typename Message>
  void queue(const Message& message) {
    outgoing_.push_back(mavlink::encode_message(sender_, message));
  }

  Px4EmulatorParams params_;
  mavlink::Sender sender_;
  double boot_s_;
  double next_heartbeat_s_;
  double next_telemetry_s_;
  bool armed_;
  mavlink::Px4Mode mode_;
  std::optional<double> last_setpoint_s_;
  // The velocity command in ENU / FLU from the newest setpoint used.
  double command_enu_[3] = {0, 0, 0};
  double command_yaw_rate_ = 0;
  std::optional<double> command_yaw_ned_;  // a yaw setpoint (type_mask 2503) instead of a rate
  bool have_command_ = false;
  std::optional<VehicleTruth> truth_;
  double origin_enu_[3] = {0, 0, 0};
  Px4EmulatorCounters counters_;
  std::string last_refusal_;
  std::vector<std::vector<std::uint8_t>> outgoing_;
};

}  // namespace flisp::sim

// The offboard entry sequence a companion computer runs against PX4
// (formats.md, "PX4 offboard"): setpoints stream first (the bridge streams
// from the first vehicle HEARTBEAT on, a hold being zero velocity), then
// DO_SET_MODE to OFFBOARD, then the COMMAND_ACK, then the mode in the
// vehicle's HEARTBEAT. Arming is never automatic: only request_arm() (an
// operator's command) sends COMPONENT_ARM_DISARM. Commands without an ACK are
// sent again after command_timeout_s, at most command_attempts times.
//
// Phases:
//   kNoVehicle    no vehicle HEARTBEAT yet, or the link was lost
//   kStreaming    vehicle heard; streaming for pre_stream_s before asking
//   kRequesting   DO_SET_MODE sent, waiting for its ACK
//   kConfirming   ACK ACCEPTED, waiting for OFFBOARD in a HEARTBEAT
//   kOffboard     the vehicle says OFFBOARD
//   kRetryWait    refused (TEMPORARILY_REJECTED, no ACK, mode not shown): asks again after retry_period_s
//   kLeftOffboard the vehicle left OFFBOARD (failsafe, pilot) or refused for good (DENIED,
//                 UNSUPPORTED, FAILED): no new request until request_offboard()
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_messages.h"

namespace flisp::mavlink_bridge {

enum class OffboardPhase { kNoVehicle, kStreaming, kRequesting, kConfirming, kOffboard, kRetryWait, kLeftOffboard };
const char* phase_name(OffboardPhase phase);

struct SequencerParams {
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;
  bool auto_offboard = true;        ///< ask for OFFBOARD once the vehicle is heard; false: only on request_offboard()
  double pre_stream_s = 1.0;        ///< setpoints streamed before DO_SET_MODE
  double command_timeout_s = 1.0;   ///< a command without its ACK is sent again after this
  std::uint32_t command_attempts = 3;
  double confirm_timeout_s = 3.0;   ///< ACK ACCEPTED but no OFFBOARD HEARTBEAT this long: ask again
  double retry_period_s = 2.0;
};

/// One command the sequencer is waiting on.
struct PendingCommand {
  mavlink::CommandLong command;
  double sent_s = 0;
  std::uint32_t attempts = 0;
};

class OffboardSequencer {
 public:
  explicit OffboardSequencer(const SequencerParams& params);

  /// A HEARTBEAT from the vehicle (the caller filters sysid/compid and type).
  void on_heartbeat(const mavlink::Heartbeat& heartbeat, double now_s);
  /// A COMMAND_ACK from the vehicle.
  void on_ack(const mavlink::CommandAck& ack, double now_s);
  /// The vehicle's HEARTBEATs stopped (link lost): back to kNoVehicle.
  void on_link_lost(double now_s);
  /// An operator's ARM (true) or DISARM (false): sent at the next tick.
  void request_arm(bool arm);
  /// Ask for OFFBOARD again (after kLeftOffboard, or with auto_offboard off).
  void request_offboard();

  /// Commands to send now (new, or again after command_timeout_s).
  std::vector<mavlink::CommandLong> tick(double now_s);

  OffboardPhase phase() const { return phase_; }
  /// Why the phase is what it is ("DO_SET_MODE TEMPORARILY_REJECTED", "vehicle left OFFBOARD
  /// for custom_mode 0x3040000", ...); "" when nothing went wrong.
  const std::string& phase_reason() const { return reason_; }
  bool vehicle_armed() const { return armed_; }
  /// Set when an arm or disarm request ended (ACK or attempts used up): what happened.
  std::optional<std::string> take_arm_outcome();

 private:
  void enter(OffboardPhase phase, double now_s, std::string reason = "");
  // Sends (or resends) `pending`; false once its attempts are used up.
  bool due(PendingCommand& pending, double now_s, std::vector<mavlink::CommandLong>& out) const;

  SequencerParams params_;
  OffboardPhase phase_ = OffboardPhase::kNoVehicle;
  double phase_since_s_ = 0;
  std::string reason_;
  bool offboard_ = false;
  bool armed_ = false;
  bool offboard_requested_ = false;
  std::optional<PendingCommand> mode_command_;
  std::optional<PendingCommand> arm_command_;
  std::optional<bool> arm_request_;  // not yet sent
  std::optional<std::string> arm_outcome_;
};

}  // namespace flisp::mavlink_bridge

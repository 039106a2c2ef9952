#include "components/mavlink_bridge/offboard_sequencer.h"

#include <cstdio>

#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"

namespace flisp::mavlink_bridge {

using namespace flisp::mavlink;

const char* phase_name(OffboardPhase phase) {
  switch (phase) {
    case OffboardPhase::kNoVehicle: return "NO_VEHICLE";
    case OffboardPhase::kStreaming: return "STREAMING";
    case OffboardPhase::kRequesting: return "REQUESTING";
    case OffboardPhase::kConfirming: return "CONFIRMING";
    case OffboardPhase::kOffboard: return "OFFBOARD";
    case OffboardPhase::kRetryWait: return "RETRY_WAIT";
    case OffboardPhase::kLeftOffboard: return "LEFT_OFFBOARD";
  }
  return "?";
}

namespace {
std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%X", value);
  return text;
}
}  // namespace

OffboardSequencer::OffboardSequencer(const SequencerParams& params) : params_(params) {}

void OffboardSequencer::enter(OffboardPhase phase, double now_s, std::string reason) {
  phase_ = phase;
  phase_since_s_ = now_s;
  reason_ = std::move(reason);
}

void OffboardSequencer::on_heartbeat(const Heartbeat& heartbeat, double now_s) {
  armed_ = (heartbeat.base_mode & kModeFlagSafetyArmed) != 0;
  const bool was_offboard = offboard_;
  offboard_ = is_offboard(heartbeat);
  switch (phase_) {
    case OffboardPhase::kNoVehicle:
      // A vehicle already in OFFBOARD (the link came back) is taken as it is.
      enter(offboard_ ? OffboardPhase::kOffboard : OffboardPhase::kStreaming, now_s);
      break;
    case OffboardPhase::kRequesting:
    case OffboardPhase::kConfirming:
    case OffboardPhase::kRetryWait:
      if (offboard_) {
        mode_command_.reset();
        enter(OffboardPhase::kOffboard, now_s);
      }
      break;
    case OffboardPhase::kOffboard:
      if (!offboard_ && was_offboard) {
        enter(OffboardPhase::kLeftOffboard, now_s, "vehicle left OFFBOARD for custom_mode " + hex(heartbeat.custom_mode));
      }
      break;
    case OffboardPhase::kStreaming:
    case OffboardPhase::kLeftOffboard:
      break;
  }
}

void OffboardSequencer::on_ack(const CommandAck& ack, double now_s) {
  const std::string result = mav_result_name(ack.result);
  if (ack.command == kCmdDoSetMode && mode_command_) {
    mode_command_.reset();
    if (phase_ != OffboardPhase::kRequesting) return;
    if (ack.result == 0) {
      if (offboard_) {
        enter(OffboardPhase::kOffboard, now_s);
      } else {
        enter(OffboardPhase::kConfirming, now_s);
      }
    } else if (ack.result == 1 || ack.result == 5) {  // TEMPORARILY_REJECTED, IN_PROGRESS: ask again later
      enter(OffboardPhase::kRetryWait, now_s, "DO_SET_MODE OFFBOARD " + result);
    } else {
      enter(OffboardPhase::kLeftOffboard, now_s, "DO_SET_MODE OFFBOARD " + result);
    }
    return;
  }
  if (ack.command == kCmdComponentArmDisarm && arm_command_) {
    const bool arm = arm_command_->command.param1 > 0.5f;
    arm_command_.reset();
    arm_outcome_ = std::string(arm ? "ARM " : "DISARM ") + result;
  }
}

void OffboardSequencer::on_link_lost(double now_s) {
  offboard_ = false;
  mode_command_.reset();
  arm_command_.reset();
  enter(OffboardPhase::kNoVehicle, now_s, "vehicle link lost");
}

void OffboardSequencer::request_arm(bool arm) { arm_request_ = arm; }

void OffboardSequencer::request_offboard() { offboard_requested_ = true; }

std::optional<std::string> OffboardSequencer::take_arm_outcome() {
  std::optional<std::string> outcome;
  outcome.swap(arm_outcome_);
  return outcome;
}

bool OffboardSequencer::due(PendingCommand& pending, double now_s, std::vector<CommandLong>& out) const {
  if (pending.attempts > 0 && now_s - pending.sent_s < params_.command_timeout_s) return true;
  if (pending.attempts >= params_.command_attempts) return false;
  // confirmation counts the retransmissions (common.xml)
  pending.command.confirmation = static_cast<std::uint8_t>(pending.attempts);
  ++pending.attempts;
  pending.sent_s = now_s;
  out.push_back(pending.command);
  return true;
}

std::vector<CommandLong> OffboardSequencer::tick(double now_s) {
  std::vector<CommandLong> out;
  if (arm_request_ && phase_ != OffboardPhase::kNoVehicle) {
    arm_command_ = PendingCommand{arm_command(params_.target_system, params_.target_component, *arm_request_), 0, 0};
    arm_request_.reset();
  }
  if (arm_command_ && !due(*arm_command_, now_s, out)) {
    arm_outcome_ = std::string(arm_command_->command.param1 > 0.5f ? "ARM" : "DISARM") + ": no COMMAND_ACK after " +
                   std::to_string(params_.command_attempts) + " attempts";
    arm_command_.reset();
  }
  const bool wanted = params_.auto_offboard || offboard_requested_;
  switch (phase_) {
    case OffboardPhase::kStreaming:
      if (wanted && now_s - phase_since_s_ >= params_.pre_stream_s) {
        offboard_requested_ = false;
        enter(OffboardPhase::kRequesting, now_s);
        mode_command_ = PendingCommand{set_offboard_mode_command(params_.target_system, params_.target_component), 0, 0};
      }
      break;
    case OffboardPhase::kRetryWait:
      if (now_s - phase_since_s_ >= params_.retry_period_s) {
        enter(OffboardPhase::kRequesting, now_s);
        mode_command_ = PendingCommand{set_offboard_mode_command(params_.target_system, params_.target_component), 0, 0};
      }
      break;
    case OffboardPhase::kConfirming:
      if (now_s - phase_since_s_ >= params_.confirm_timeout_s) {
        enter(OffboardPhase::kRetryWait, now_s, "DO_SET_MODE ACCEPTED but the HEARTBEAT does not show OFFBOARD");
      }
      break;
    case OffboardPhase::kLeftOffboard:
      if (offboard_requested_) enter(OffboardPhase::kStreaming, now_s);
      break;
    case OffboardPhase::kNoVehicle:
    case OffboardPhase::kRequesting:
    case OffboardPhase::kOffboard:
      break;
  }
  if (phase_ == OffboardPhase::kRequesting && mode_command_ && !due(*mode_command_, now_s, out)) {
    mode_command_.reset();
    enter(OffboardPhase::kRetryWait, now_s,
          "DO_SET_MODE OFFBOARD: no COMMAND_ACK after " + std::to_string(params_.command_attempts) + " attempts");
  }
  return out;
}

}  // namespace flisp::mavlink_bridge

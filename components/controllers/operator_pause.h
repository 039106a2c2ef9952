// The operator's pause of a vehicle (OperatorCommand HOLD / RESUME from the
// ground-station monitor), kept by a follower: whether it is paused and why. The
// follower brakes for a pause as for any hold (ugv_stop_ramp.h).
// Plain data, no framework: ugv/trajectory_follower maps the messages onto it.
#pragma once

#include <string>
#include <utility>


namespace flisp::control {

struct OperatorPauseParams {
  std::string vehicle = "ugv";   ///< commands for this target, or for "" (every receiver), apply
  double max_command_age_s = 5;  ///< older commands (by their stamp) are ignored [s]
};

enum class OperatorOrderKind { kPause, kResume, kOther };

class OperatorPause {
 public:
  explicit OperatorPause(OperatorPauseParams params) : params_(std::move(params)) {}

  /// Applies one command. Returns what changed, for the log ("paused by
  /// monitor:alice: operator pause from the monitor", "resumed by ...", "ignored
  /// ... (7.2 s old)"), or "" when the command is not this vehicle's, is not a
  /// pause or resume, or does not change the state.
  std::string apply(const std::string& target, OperatorOrderKind kind, const std::string& source,
                    const std::string& reason, double age_s);

  bool paused() const { return paused_; }
  /// The hold reason while paused: "operator pause (<source>): <reason>".
  const std::string& reason() const { return reason_; }
  const OperatorPauseParams& params() const { return params_; }

 private:
  OperatorPauseParams params_;
  bool paused_ = false;
  std::string reason_;
};


}  // namespace flisp::control

// A UGV hold's stop within the braking limit. A hold (stale input, a BLOCKED
// path, ...) used to command zero speed at once: a step the vehicle's inner
// loop would follow with whatever braking it has, beyond the limits the
// trajectories respect. Instead the commanded forward speed ramps from the last
// tracking command to zero at max_brake_mps2, the yaw rate scaled with it so
// that the vehicle keeps the curvature it was driving (in a curved tunnel a
// straight stop would head for the wall). Only at rest is a hold commanded.
#pragma once

#include <optional>

#include "components/controllers/ugv_pd_controller.h"

namespace flisp::control {

class UgvStopRamp {
 public:
  /// max_brake_mps2 > 0.
  explicit UgvStopRamp(double max_brake_mps2) : max_brake_mps2_(max_brake_mps2) {}

  /// A tracking command sent at t_s: a later stop starts from it.
  void track(const UgvCommand& command, double t_s);
  /// The command at t_s while holding: forward speed |v0| - a (t - t0) towards
  /// zero, yaw rate w0 v / v0; none once at rest (then command the hold). The
  /// first call after track() starts the ramp at that command's time, so the
  /// step between the two commands is within the limit too.
  std::optional<UgvCommand> brake(double t_s);

 private:
  double max_brake_mps2_;
  UgvCommand from_;            // the last tracking command
  double from_t_s_ = 0.0;      // when it was sent
  bool moving_ = false;        // from_ is not at rest and no ramp has ended
};

}  // namespace flisp::control

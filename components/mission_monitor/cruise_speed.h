// The UGV's ground-truth speed while it cruises: the samples taken once its
// follower has been commanding motion (no hold) for `settle_s`, so that the
// start-up ramp and the ramps after each hold are left out. What remains is the
// speed variation the paper's constant-velocity mode is about (III-D).
#pragma once

#include <limits>

#include "components/mission_monitor/sample_stats.h"

namespace flisp::mission {

class CruiseSpeed {
 public:
  explicit CruiseSpeed(double settle_s) : settle_s_(settle_s) {}

  /// The follower's newest command: holding or not, at t [s].
  void command(double t_s, bool hold);
  /// A ground-truth speed sample [m/s] at t [s].
  void speed(double t_s, double speed_mps);

  double settle_s() const { return settle_s_; }
  const RunningStats& stats() const { return stats_; }

 private:
  double settle_s_;
  double moving_since_s_ = std::numeric_limits<double>::infinity();  // no command yet
  bool holding_ = true;
  RunningStats stats_;
};

}  // namespace flisp::mission

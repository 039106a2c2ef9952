// The UGV's ground-truth speed while it cruises: the samples taken once its
// follower has been commanding motion (no hold) for `settle_s`, so that the
// start-up ramp and the ramps after each hold are left out. What remains is the
// speed variation the paper's constant-velocity mode is about (III-D).
//
// A sample is judged by the commands stamped before it: one stamped at its own
// time moves the vehicle only from its next step on, and the monitor gets the
// two of one tick in either order, so going by the newest command to arrive
// would count a different set of samples on each run.
#pragma once

#include <deque>

#include "components/mission_monitor/sample_stats.h"

namespace flisp::mission {

class CruiseSpeed {
 public:
  explicit CruiseSpeed(double settle_s) : settle_s_(settle_s) {}

  /// The follower's command at t [s]: holding or not; in time order.
  void command(double t_s, bool hold);
  /// A ground-truth speed sample [m/s] at t [s]; in time order.
  void speed(double t_s, double speed_mps);

  double settle_s() const { return settle_s_; }
  const RunningStats& stats() const { return stats_; }

 private:
  // A change between holding and moving, at the first command of the new state.
  struct Switch {
    double t_s;
    bool hold;
  };

  double settle_s_;
  // Oldest first, from the newest one before the last sample on (none: no
  // command yet, which counts as holding).
  std::deque<Switch> switches_;
  RunningStats stats_;
};

}  // namespace flisp::mission

// Pairs each UAV pose with the UGV's at the same simulated time (or the newest
// before it), once the UGV's stream has reached that time. Both vehicles
// publish their ground truth at every tick, and the monitor gets the two of
// one tick in either order: paired on arrival with the newest UGV pose, a UAV
// pose would be measured against the UGV's of its own tick on one run and the
// tick before on another.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

namespace flisp::mission {

class PosePairing {
 public:
  struct Pair {
    double t_s;            ///< the UAV pose's time
    Eigen::Vector3d uav;
    Eigen::Vector3d ugv;   ///< at t_s, or the newest before it
  };

  /// Each stream in time order; each returns the pairs it completes. A UAV
  /// pose older than every UGV pose kept is dropped: nothing to measure against.
  std::vector<Pair> ugv(double t_s, const Eigen::Vector3d& position);
  std::vector<Pair> uav(double t_s, const Eigen::Vector3d& position);

 private:
  struct Timed {
    double t_s;
    Eigen::Vector3d position;
  };
  std::vector<Pair> resolve();

  std::deque<Timed> ugv_;          // the newest UGV poses, oldest first
  std::deque<Timed> uav_waiting_;  // UAV poses newer than every UGV pose
};

}  // namespace flisp::mission

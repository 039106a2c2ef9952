#include "components/mission_monitor/pose_pairing.h"

namespace flisp::mission {

namespace {
// UGV poses kept: at 100 Hz, 0.64 s; a UAV pose waits for at most one tick.
constexpr std::size_t kUgvKept = 64;
}  // namespace

std::vector<PosePairing::Pair> PosePairing::ugv(double t_s, const Eigen::Vector3d& position) {
  ugv_.push_back({t_s, position});
  if (ugv_.size() > kUgvKept) ugv_.pop_front();
  return resolve();
}

std::vector<PosePairing::Pair> PosePairing::uav(double t_s, const Eigen::Vector3d& position) {
  uav_waiting_.push_back({t_s, position});
  return resolve();
}

std::vector<PosePairing::Pair> PosePairing::resolve() {
  std::vector<Pair> pairs;
  while (!uav_waiting_.empty() && !ugv_.empty() && uav_waiting_.front().t_s <= ugv_.back().t_s) {
    const Timed& uav = uav_waiting_.front();
    for (auto it = ugv_.rbegin(); it != ugv_.rend(); ++it) {
      if (it->t_s <= uav.t_s) {
        pairs.push_back({uav.t_s, uav.position, it->position});
        break;
      }
    }
    uav_waiting_.pop_front();
  }
  return pairs;
}

}  // namespace flisp::mission

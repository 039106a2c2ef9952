// The lintel of config/worlds/sluice_gate.yaml (and _reverse): the gate's solid
// above its opening, x (the station on that straight) in [60, 61], z (above the
// floor) >= 3.5, across the whole tunnel; for the lintel memory's tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace flisp::uav::test {

constexpr double kSluiceGateFaceM = 60.0, kSluiceGateBackM = 61.0, kSluiceLintelM = 3.5;

/// The least distance from the polyline `world_path` (world frame) to the
/// lintel, sampled every 1/20 of a segment; +infinity for fewer than 2 points.
inline double lintel_clearance(const std::vector<Eigen::Vector3d>& world_path) {
  double best = INFINITY;
  for (std::size_t j = 0; j + 1 < world_path.size(); ++j) {
    for (int k = 0; k <= 20; ++k) {
      const Eigen::Vector3d p = world_path[j] + (k / 20.0) * (world_path[j + 1] - world_path[j]);
      const double dx = std::max({kSluiceGateFaceM - p.x(), 0.0, p.x() - kSluiceGateBackM});
      const double dz = std::max(kSluiceLintelM - p.z(), 0.0);
      best = std::min(best, std::hypot(dx, dz));
    }
  }
  return best;
}

}  // namespace flisp::uav::test

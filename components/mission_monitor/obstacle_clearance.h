// How far a point is from each kind of obstacle of a simulated world: the
// tunnel wall, the sluice gates and the people. WorldQueries::clearance gives
// only the nearest of all (the floor included, which a UGV always touches);
// the summary wants each kind on its own.
//
// - wall: the lining above the floor (SectionProfile's floor/wall split), in
//   the cross-section plane at the point's station (0 outside the lining);
// - gate: the gate slab with its opening cut out; the distance along the
//   tunnel is measured along the centreline (a gate on a curve is off by the
//   curvature times the lateral offset, under 2 % in the shipped worlds);
// - person: the person's cylinder where it is at time t.
// A kind the world does not have is +infinity.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::mission {

struct Clearances {
  double station_m = 0.0;  ///< where the point is along the tunnel
  double wall_m = 0.0;
  double gate_m = 0.0;
  double person_m = 0.0;
};

class ObstacleClearance {
 public:
  explicit ObstacleClearance(const sim::World& world);
  ~ObstacleClearance();
  ObstacleClearance(ObstacleClearance&&) noexcept;
  ObstacleClearance& operator=(ObstacleClearance&&) noexcept;

  /// Distances from `point` (world frame) at simulated time t [s], each >= 0.
  Clearances at(const Eigen::Vector3d& point, double t_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::mission

// The collisions the simulator reported: how many per vehicle, and the first few.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/mission_monitor/vehicle.h"

namespace flisp::mission {

struct CollisionEvent {
  double t_s = 0.0;
  Vehicle vehicle = Vehicle::kUgv;
  std::string obstacle;  ///< "wall", "floor", "gate NAME", "person NAME"
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< world frame [m]
  double penetration_m = 0.0;
};

class CollisionLog {
 public:
  /// Keeps the first `listed` collisions in full.
  explicit CollisionLog(std::size_t listed) : listed_(listed) {}
  void add(const CollisionEvent& event);

  std::size_t count() const { return counts_[0] + counts_[1]; }
  std::size_t count(Vehicle vehicle) const { return counts_[static_cast<std::size_t>(vehicle)]; }
  const std::vector<CollisionEvent>& first() const { return first_; }
  /// The newest collision; only when count() > 0.
  const CollisionEvent& last() const { return last_; }

 private:
  std::size_t listed_;
  std::array<std::size_t, 2> counts_{};
  std::vector<CollisionEvent> first_;
  CollisionEvent last_;
};

}  // namespace flisp::mission

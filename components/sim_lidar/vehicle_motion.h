// Where the vehicle is during a sweep: its last known pose, moved on with its
// twist. A spinning LiDAR takes 50-100 ms per turn while the vehicle drives,
// so each column is cast from its own pose (the motion distortion a real scan
// has and a deskewing consumer removes with the points' `t`).
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

namespace flisp::sim {

struct VehicleMotion {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< base frame in the world at stamp_ns
  int64_t stamp_ns = 0;
  Eigen::Vector3d linear_mps = Eigen::Vector3d::Zero();    ///< body frame
  Eigen::Vector3d angular_rps = Eigen::Vector3d::Zero();   ///< body frame

  /// The pose at t_ns (before or after the stamp), the twist held constant:
  /// rotation exp(w dt), translation along the mid-interval heading (second order).
  Eigen::Isometry3d at(int64_t t_ns) const;
};

}  // namespace flisp::sim

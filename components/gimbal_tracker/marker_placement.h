// Where the marker plate sits on the UAV, from the tracker's own parameters
// (defaults: the simulator's UAV, docs/components/sim_gimbal.md "Marker"):
// at `centre` in the body frame (FLU), facing backwards and tilted down by
// `pitch_rad`. The marker's frame is ArUco's: x right and y up seen from in
// front, z out of the face.
#pragma once

#include <Eigen/Geometry>

namespace flisp::tracker {

struct MarkerPlacement {
  Eigen::Vector3d centre{-0.27, 0.0, -0.03};
  double pitch_rad = 0.5236;  ///< facing direction below the body's -x: 0 back, pi/2 down
};

Eigen::Isometry3d body_from_marker(const MarkerPlacement& marker);

/// Yaw of a rotation (heading of its x axis about z).
double yaw_of(const Eigen::Matrix3d& rotation);

}  // namespace flisp::tracker

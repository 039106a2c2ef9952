#include "components/gimbal_tracker/marker_placement.h"

#include <cmath>

namespace flisp::tracker {

Eigen::Isometry3d body_from_marker(const MarkerPlacement& marker) {
  const Eigen::Vector3d z(-std::cos(marker.pitch_rad), 0.0, -std::sin(marker.pitch_rad));
  const Eigen::Vector3d x = -Eigen::Vector3d::UnitY();  // right, for a viewer behind the UAV
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(marker.centre);
  t.rotate(r);
  return t;
}

double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

}  // namespace flisp::tracker

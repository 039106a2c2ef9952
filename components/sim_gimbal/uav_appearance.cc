#include "components/sim_gimbal/uav_appearance.h"

#include <cmath>

namespace flisp::sim {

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

std::array<Eigen::Vector3d, 4> marker_corners(const MarkerPlacement& marker,
                                              const Eigen::Isometry3d& frame_from_body,
                                              double scale) {
  const Eigen::Isometry3d frame_from_marker = frame_from_body * body_from_marker(marker);
  const double h = 0.5 * marker.side_m * scale;
  return {frame_from_marker * Eigen::Vector3d(-h, h, 0.0),
          frame_from_marker * Eigen::Vector3d(h, h, 0.0),
          frame_from_marker * Eigen::Vector3d(h, -h, 0.0),
          frame_from_marker * Eigen::Vector3d(-h, -h, 0.0)};
}

}  // namespace flisp::sim

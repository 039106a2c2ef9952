// What the UGV's sensors see of the UAV: its body as a box (for the LiDAR and
// the camera's silhouette) and a fiducial marker plate on it.
//
// The marker sits on a plate at the rear of the UAV, facing backwards and
// tilted down by `pitch_rad` (0: straight back, pi/2: on the underside facing
// down). The UGV follows the UAV along the tunnel and looks forward and up at
// it, at elevations of roughly 5-40 degrees; a plate tilted 30 degrees down
// faces that camera within 35 degrees over the whole range, where an
// underside marker would be seen at grazing angles whenever the UAV is more
// than a few metres ahead.
#pragma once

#include <array>

#include <Eigen/Geometry>

namespace flisp::sim {

struct MarkerPlacement {
  double side_m = 0.20;  ///< of the marker's black square (ArUco's markerLength)
  Eigen::Vector3d centre{-0.27, 0.0, -0.03};  ///< in the UAV body frame (FLU) [m]
  double pitch_rad = 0.5236;  ///< tilt of the facing direction below the body's -x
};

struct UavAppearance {
  Eigen::Vector3d half_extents{0.25, 0.25, 0.08};  ///< body box around base_link [m]
  MarkerPlacement marker;
};

/// The marker's frame in the body frame, as OpenCV's ArUco defines it: origin at
/// the centre, x to the right and y up as seen from in front, z out of the face.
Eigen::Isometry3d body_from_marker(const MarkerPlacement& marker);

/// The four corners of the black square in ArUco's order (top-left, top-right,
/// bottom-right, bottom-left, seen from in front), in the frame of `frame_from_body`.
std::array<Eigen::Vector3d, 4> marker_corners(const MarkerPlacement& marker,
                                              const Eigen::Isometry3d& frame_from_body,
                                              double scale = 1.0);

}  // namespace flisp::sim

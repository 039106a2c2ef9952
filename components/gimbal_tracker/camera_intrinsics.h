// The tracker camera's calibration: pinhole with OpenCV's k1, k2, p1, p2
// distortion (what cv::calibrateCamera estimates). Defaults: the simulator's
// camera (docs/components/sim_gimbal.md, "Camera"); the real rig's
// calibration replaces them through the component's parameters.
#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace flisp::tracker {

struct CameraIntrinsics {
  uint32_t width = 720;
  uint32_t height = 540;
  double fx = 507.2;
  double fy = 507.2;
  double cx = 359.5;
  double cy = 269.5;
  double k1 = -0.09;
  double k2 = 0.05;
  double p1 = 0.0;
  double p2 = 0.0;
};

/// Pixel of a point in the camera's optical frame, distortion included;
/// nothing for points less than 5 cm in front.
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& camera, const Eigen::Vector3d& point);

/// Unit ray in the optical frame through a (distorted) pixel.
Eigen::Vector3d pixel_ray(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel);

}  // namespace flisp::tracker

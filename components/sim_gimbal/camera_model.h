// A pinhole camera with OpenCV's radial-tangential distortion (k1, k2, p1, p2),
// the model cv::calibrateCamera estimates, so a real calibration drops in.
#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

namespace flisp::sim {

/// Defaults: a 720x540 global-shutter mono camera (Sony IMX287, 6.9 um pixels,
/// e.g. FLIR Blackfly S BFS-U3-04S2M) behind a 3.5 mm lens: f = 507 px, a field
/// of view of 71 x 56 degrees, with the mild barrel distortion of such a lens.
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

  bool distorted() const { return k1 != 0.0 || k2 != 0.0 || p1 != 0.0 || p2 != 0.0; }
};

/// Normalised image coordinates (x/z, y/z) with the distortion applied.
Eigen::Vector2d distort(const CameraIntrinsics& camera, const Eigen::Vector2d& normalised);
/// The inverse of distort(), by fixed-point iteration (as cv::undistortPoints).
Eigen::Vector2d undistort(const CameraIntrinsics& camera, const Eigen::Vector2d& distorted);

/// Pixel of a point in the camera's optical frame (z forward), distortion
/// included; nothing for points less than `min_depth_m` in front.
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& camera, const Eigen::Vector3d& point,
                                       double min_depth_m = 0.05);

}  // namespace flisp::sim

#include "components/gimbal_tracker/camera_intrinsics.h"

namespace flisp::tracker {
namespace {

Eigen::Vector2d distort(const CameraIntrinsics& c, const Eigen::Vector2d& n) {
  const double x = n.x();
  const double y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + c.k1 * r2 + c.k2 * r2 * r2;
  return {x * radial + 2.0 * c.p1 * x * y + c.p2 * (r2 + 2.0 * x * x),
          y * radial + c.p1 * (r2 + 2.0 * y * y) + 2.0 * c.p2 * x * y};
}

}  // namespace

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& c, const Eigen::Vector3d& p) {
  if (p.z() < 0.05) return std::nullopt;
  const Eigen::Vector2d d = distort(c, {p.x() / p.z(), p.y() / p.z()});
  return Eigen::Vector2d(c.fx * d.x() + c.cx, c.fy * d.y() + c.cy);
}

Eigen::Vector3d pixel_ray(const CameraIntrinsics& c, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d d((pixel.x() - c.cx) / c.fx, (pixel.y() - c.cy) / c.fy);
  // Fixed-point inversion of distort(), as cv::undistortPoints does; it
  // converges for the mild distortion of real lenses inside their image.
  Eigen::Vector2d n = d;
  for (int i = 0; i < 20; ++i) n += d - distort(c, n);
  return Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
}

}  // namespace flisp::tracker

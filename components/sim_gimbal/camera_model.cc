#include "components/sim_gimbal/camera_model.h"

namespace flisp::sim {

Eigen::Vector2d distort(const CameraIntrinsics& c, const Eigen::Vector2d& n) {
  const double x = n.x();
  const double y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + c.k1 * r2 + c.k2 * r2 * r2;
  return {x * radial + 2.0 * c.p1 * x * y + c.p2 * (r2 + 2.0 * x * x),
          y * radial + c.p1 * (r2 + 2.0 * y * y) + 2.0 * c.p2 * x * y};
}

Eigen::Vector2d undistort(const CameraIntrinsics& c, const Eigen::Vector2d& d) {
  // Converges for the mild distortion of real lenses inside their image; 20
  // rounds take the error far below a thousandth of a pixel.
  Eigen::Vector2d n = d;
  for (int i = 0; i < 20; ++i) n += d - distort(c, n);
  return n;
}

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& c, const Eigen::Vector3d& p,
                                       double min_depth_m) {
  if (p.z() < min_depth_m) return std::nullopt;
  const Eigen::Vector2d d = distort(c, {p.x() / p.z(), p.y() / p.z()});
  return Eigen::Vector2d(c.fx * d.x() + c.cx, c.fy * d.y() + c.cy);
}

}  // namespace flisp::sim

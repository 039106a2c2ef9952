#include "components/trajectory/non_uniform_bspline.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace flisp::trajectory {

NonUniformBSpline::NonUniformBSpline(std::vector<Eigen::Vector3d> control, std::vector<double> knots,
                                     int degree)
    : control_(std::move(control)), knots_(std::move(knots)), degree_(degree) {
  if (degree_ < 0 || degree_ > kMaxDegree || control_.size() < static_cast<std::size_t>(degree_) + 1 ||
      knots_.size() != control_.size() + static_cast<std::size_t>(degree_) + 1) {
    throw std::invalid_argument("NonUniformBSpline: need degree+1 control points and "
                                "control.size() + degree + 1 knots");
  }
}

Eigen::Vector3d NonUniformBSpline::position(double t_in) const {
  const double t = std::clamp(t_in, begin_s(), end_s());
  const std::size_t p = static_cast<std::size_t>(degree_);
  // The span k with knots[k] <= t < knots[k+1], k in [p, n-1].
  std::size_t k = p;
  while (k + 1 < control_.size() && knots_[k + 1] <= t) ++k;
  // de Boor: d_j = control[j + k - p], j = 0..p.
  std::array<Eigen::Vector3d, kMaxDegree + 1> d;
  for (std::size_t j = 0; j <= p; ++j) d[j] = control_[j + k - p];
  for (std::size_t r = 1; r <= p; ++r) {
    for (std::size_t j = p; j >= r; --j) {
      const double left = knots_[j + k - p];
      const double right = knots_[j + 1 + k - r];
      const double alpha = right > left ? (t - left) / (right - left) : 0.0;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

NonUniformBSpline NonUniformBSpline::derivative() const {
  if (degree_ == 0) {
    return NonUniformBSpline({Eigen::Vector3d::Zero()}, {begin_s(), end_s()}, 0);
  }
  const std::size_t p = static_cast<std::size_t>(degree_);
  std::vector<Eigen::Vector3d> control;
  for (std::size_t i = 0; i + 1 < control_.size(); ++i) {
    const double span = knots_[i + p + 1] - knots_[i + 1];
    control.push_back(span > 0.0 ? Eigen::Vector3d(static_cast<double>(p) *
                                                   (control_[i + 1] - control_[i]) / span)
                                 : Eigen::Vector3d::Zero());
  }
  std::vector<double> knots(knots_.begin() + 1, knots_.end() - 1);
  return NonUniformBSpline(std::move(control), std::move(knots), degree_ - 1);
}

CubicBSpline::CubicBSpline(const NonUniformBSpline& spline)
    : position_(spline), velocity_(position_.derivative()), acceleration_(velocity_.derivative()) {}

double CubicBSpline::curvature(double t) const {
  const Eigen::Vector3d v = velocity(t);
  const double speed = v.norm();
  if (speed < 1e-9) return 0.0;
  return v.cross(acceleration(t)).norm() / (speed * speed * speed);
}

}  // namespace flisp::trajectory

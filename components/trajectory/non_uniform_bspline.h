// A clamped non-uniform B-spline of any degree (cubic for the UAV, paper
// section IV-C): evaluation by de Boor's algorithm, derivatives as the
// B-splines of the differenced control points.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::trajectory {

class NonUniformBSpline {
 public:
  static constexpr int kMaxDegree = 5;
  /// `degree` in [0, kMaxDegree]; `knots` non-decreasing, knots.size() == control.size() + degree + 1; the
  /// curve is defined on [knots[degree], knots[control.size()]].
  NonUniformBSpline(std::vector<Eigen::Vector3d> control, std::vector<double> knots, int degree);

  int degree() const { return degree_; }
  double begin_s() const { return knots_[static_cast<std::size_t>(degree_)]; }
  double end_s() const { return knots_[control_.size()]; }
  const std::vector<Eigen::Vector3d>& control_points() const { return control_; }
  const std::vector<double>& knots() const { return knots_; }

  /// The curve at t, clamped to [begin_s, end_s].
  Eigen::Vector3d position(double t) const;
  /// The spline of the first derivative (degree - 1).
  NonUniformBSpline derivative() const;

 private:
  std::vector<Eigen::Vector3d> control_;
  std::vector<double> knots_;
  int degree_;
};

/// A cubic B-spline with its first two derivatives, evaluated together.
class CubicBSpline {
 public:
  explicit CubicBSpline(const NonUniformBSpline& spline);
  const NonUniformBSpline& spline() const { return position_; }
  Eigen::Vector3d position(double t) const { return position_.position(t); }
  Eigen::Vector3d velocity(double t) const { return velocity_.position(t); }
  Eigen::Vector3d acceleration(double t) const { return acceleration_.position(t); }
  /// |v x a| / |v|^3; 0 where the curve stands still.
  double curvature(double t) const;

 private:
  NonUniformBSpline position_;
  NonUniformBSpline velocity_;
  NonUniformBSpline acceleration_;
};

}  // namespace flisp::trajectory

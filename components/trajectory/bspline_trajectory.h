// The UAV's trajectory (paper section IV-C): a cubic non-uniform B-spline over
// the path's waypoints, its knot spans from a time allocation that is
// stretched at corners by the curvature-aware factor of eq. 40,
//
//     lambda_curv = 1 + k_curv (1 - cos theta)^p,   k_curv = 8, p = 1.5,
//
// theta the heading change at the span, followed by a final time-scaling pass
// that lengthens every span still over the speed or acceleration limit
// (checked by dense sampling) until the whole spline complies.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/trajectory/non_uniform_bspline.h"
#include "components/trajectory/trajectory.h"

namespace flisp::trajectory {

struct BSplineOptions {
  Limits limits;
  bool curvature_aware = true;  ///< apply eq. 40 (false: distance-based allocation only)
  double k_curv = 8.0;          ///< eq. 40 gain
  double p_curv = 1.5;          ///< eq. 40 exponent
  int max_scaling_rounds = 60;  ///< of the final pass
  double sample_step_s = 0.02;  ///< dense sampling of the final pass
};

/// Eq. 40 for a heading change theta [rad].
double curvature_time_factor(double theta_rad, double k_curv, double p_curv);

class BSplineTrajectory : public Trajectory {
 public:
  /// From `start` (the state commanded now: position, velocity, acceleration)
  /// through the waypoints (as control points; the first is the next one ahead)
  /// to rest at the last. Needs at least one waypoint.
  BSplineTrajectory(const TrajectoryState& start, const std::vector<Eigen::Vector3d>& waypoints,
                    const BSplineOptions& options);

  double duration_s() const override { return spline_.spline().end_s(); }
  TrajectoryState sample(double t_s) const override;

  const CubicBSpline& spline() const { return spline_; }
  /// Knot spans [s] after the final pass, and eq. 40's factor applied to each.
  const std::vector<double>& span_durations() const { return spans_; }
  const std::vector<double>& curvature_factors() const { return factors_; }
  bool within_limits() const { return within_limits_; }

 private:
  static CubicBSpline make_spline(const TrajectoryState& start,
                                  std::vector<Eigen::Vector3d> control,
                                  const std::vector<double>& spans);

  std::vector<double> spans_;
  std::vector<double> factors_;
  CubicBSpline spline_;
  double first_yaw_rad_ = 0.0;  ///< heading when at rest at the start
  double last_yaw_rad_ = 0.0;   ///< and at the end
  bool within_limits_ = false;
};

}  // namespace flisp::trajectory

// The UGV's constant-speed cruise (paper section III-D: the offline
// reconstruction "necessitates a strictly constant velocity and a jitter-free
// trajectory"): the path smoothed into a cubic B-spline with the waypoints as
// control points, parametrised by arc length, travelled at one speed; the
// only speed changes are a ramp from the commanded speed at the start and a
// stop at the end, both at the acceleration limit. The cruise speed is lowered
// where needed so that the lateral acceleration v^2 kappa and the yaw rate
// v kappa stay within the limits everywhere on the path.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/trajectory/non_uniform_bspline.h"
#include "components/trajectory/trajectory.h"

namespace flisp::trajectory {

struct CruiseOptions {
  double speed_mps = 0.8;  ///< the requested constant speed
  Limits limits;           ///< speed cap; max_accel_mps2 for the ramps and the lateral acceleration
  double max_yaw_rate_rps = 0.5;
  double table_step_m = 0.01;  ///< arc-length table resolution
};

class CruiseTrajectory : public Trajectory {
 public:
  /// From `start` (the commanded state: its position, and its speed along its
  /// velocity's direction) along the smoothed waypoints to rest at the last.
  CruiseTrajectory(const TrajectoryState& start, const std::vector<Eigen::Vector3d>& waypoints,
                   const CruiseOptions& options);

  double duration_s() const override { return t_end_; }
  TrajectoryState sample(double t_s) const override;

  double length_m() const { return arc_.back(); }
  /// The constant speed travelled, and why it is below the requested one ("" if not).
  double cruise_speed_mps() const { return v_c_; }
  const std::string& speed_limited_by() const { return limited_by_; }
  /// Time interval of the constant-speed phase.
  double cruise_begin_s() const { return t_cruise_begin_; }
  double cruise_end_s() const { return t_cruise_end_; }
  /// (max - min) / mean of |dp/dt| by finite differences of positions every
  /// `step_s` over the constant-speed phase: what the reconstruction sees.
  double speed_variation(double step_s) const;

 private:
  double arc_length_at(double t) const;           // s(t)
  double speed_at(double t) const;                // ds/dt
  double parameter_at_arc(double s) const;        // u(s) from the table
  CubicBSpline curve_;
  std::vector<double> arc_;    ///< arc length at table entry i
  std::vector<double> param_;  ///< spline parameter at table entry i
  double v0_ = 0.0, v_c_ = 0.0, accel_ = 0.0;
  double t_cruise_begin_ = 0.0, t_cruise_end_ = 0.0, t_end_ = 0.0;
  double s_cruise_begin_ = 0.0, s_cruise_end_ = 0.0;
  std::string limited_by_;
};

}  // namespace flisp::trajectory

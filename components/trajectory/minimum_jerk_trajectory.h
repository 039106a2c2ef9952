// The UGV's trajectory (paper section IV-C): minimum-jerk quintics (eq. 36)
// between the path's waypoints, with dynamic time reallocation so that speed
// and acceleration stay within the limits (the approach of the paper's [57]:
// durations from a trapezoidal speed profile along the waypoints, then every
// segment that exceeds a limit is lengthened by the ratio of its excess, and
// the boundary states are recomputed, until all segments comply).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/trajectory/quintic_segment.h"
#include "components/trajectory/trajectory.h"

namespace flisp::trajectory {

struct MinimumJerkOptions {
  Limits limits;
  int max_reallocations = 60;  ///< rounds of reallocation before giving up
  double sample_step_s = 0.02; ///< dense sampling that checks the limits
};

class MinimumJerkTrajectory : public Trajectory {
 public:
  /// From `start` (position, velocity, acceleration: the state commanded now)
  /// through `waypoints` (the first is the next one ahead, not the start), to
  /// rest at the last. Needs at least one waypoint.
  MinimumJerkTrajectory(const TrajectoryState& start, const std::vector<Eigen::Vector3d>& waypoints,
                        const MinimumJerkOptions& options);

  double duration_s() const override { return total_s_; }
  TrajectoryState sample(double t_s) const override;

  const std::vector<QuinticSegment>& segments() const { return segments_; }
  /// False when max_reallocations rounds did not bring every segment within the limits.
  bool within_limits() const { return within_limits_; }
  int reallocations() const { return reallocations_; }

 private:
  void build(const std::vector<double>& durations);

  TrajectoryState start_;
  std::vector<Eigen::Vector3d> points_;  ///< start position, then the waypoints
  std::vector<QuinticSegment> segments_;
  std::vector<double> begin_s_;  ///< start time of each segment
  double total_s_ = 0.0;
  bool within_limits_ = false;
  int reallocations_ = 0;
};

}  // namespace flisp::trajectory

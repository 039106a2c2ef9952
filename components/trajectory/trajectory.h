// A time-parametrised reference for a vehicle: position, velocity,
// acceleration and yaw at time t after its start (paper section IV-C: "discrete
// waypoints are converted into continuous, time-parameterized trajectories").
#pragma once

#include <Eigen/Core>

namespace flisp::trajectory {

/// The reference at one instant; also the state a new plan starts from.
struct TrajectoryState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double yaw_rad = 0.0;       ///< heading of the motion in the xy plane
  double yaw_rate_rps = 0.0;  ///< its rate (curvature times speed) [rad/s]
};

/// Dynamic limits a trajectory must respect (norms of the 3D vectors).
struct Limits {
  double max_speed_mps = 1.0;
  double max_accel_mps2 = 0.5;
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual double duration_s() const = 0;
  /// The reference at t, clamped to [0, duration_s()].
  virtual TrajectoryState sample(double t_s) const = 0;
};

/// Yaw and yaw rate of planar motion with velocity v and acceleration a;
/// `fallback_yaw` when the vehicle is (nearly) still.
void set_heading(TrajectoryState& state, double fallback_yaw_rad);

/// Largest speed and acceleration norm of `trajectory` sampled every `step_s`.
struct SampledPeaks {
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
};
SampledPeaks sampled_peaks(const Trajectory& trajectory, double step_s);

}  // namespace flisp::trajectory

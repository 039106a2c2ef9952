// The UAV's position and velocity in the UGV's base_link: a constant-velocity
// Kalman filter fed by camera bearings (marker or bright blob), camera marker
// poses (position with a covariance long along the line of sight, as PnP
// ranges a small marker poorly) and LiDAR cluster positions, each with its
// own noise. Measurements whose Mahalanobis distance exceeds a chi-square
// gate are rejected as outliers.
//
// The filter runs in the UGV's body frame, which turns with the vehicle: each
// prediction rotates the state by the UGV's yaw over the step (its yaw rate
// is a known input), so the state's velocity is the UAV's velocity relative
// to the UGV, free of the apparent motion that turning the UGV causes.
#pragma once

#include <Eigen/Core>

namespace flisp::tracker {

struct KalmanParams {
  double accel_noise = 0.2;        ///< white acceleration spectral density [m^2/s^3]
  double initial_speed_sigma = 2.0;  ///< velocity std. dev. at initialisation [m/s]
  double gate_bearing = 13.8;      ///< chi-square, 2 dof (99.9 %)
  double gate_position = 16.3;     ///< chi-square, 3 dof (99.9 %)
};

class UavKalmanFilter {
 public:
  explicit UavKalmanFilter(const KalmanParams& params) : params_(params) {}

  /// Starts at `position` with covariance `covariance`, velocity 0 (uncertain).
  void initialise(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance);
  bool initialised() const { return initialised_; }
  void reset() { initialised_ = false; }

  /// Advances by dt_s while the UGV turns at `ugv_yaw_rate` [rad/s].
  void predict(double dt_s, double ugv_yaw_rate);

  /// The UAV is on the ray from `origin` along `direction`, within
  /// `sigma_rad` (std. dev. of each angle). Returns false when gated out.
  bool update_bearing(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double sigma_rad);
  /// A direct position measurement. Returns false when gated out.
  bool update_position(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance);

  Eigen::Vector3d position() const { return x_.head<3>(); }
  Eigen::Vector3d velocity() const { return x_.tail<3>(); }
  Eigen::Matrix3d position_covariance() const { return P_.topLeftCorner<3, 3>(); }
  Eigen::Matrix3d velocity_covariance() const { return P_.bottomRightCorner<3, 3>(); }

 private:
  template <int M>
  bool update(const Eigen::Matrix<double, M, 1>& residual, const Eigen::Matrix<double, M, 6>& H,
              const Eigen::Matrix<double, M, M>& R, double gate);

  KalmanParams params_;
  bool initialised_ = false;
  Eigen::Matrix<double, 6, 1> x_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
};

/// Covariance of a point at `range_m` along the unit `direction`, with
/// `sigma_rad` across it (each axis) and `sigma_range_m` along it.
Eigen::Matrix3d line_of_sight_covariance(const Eigen::Vector3d& direction, double range_m,
                                         double sigma_rad, double sigma_range_m);

}  // namespace flisp::tracker

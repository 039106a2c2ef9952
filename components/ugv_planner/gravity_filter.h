// Stage 1's roll and pitch need the direction of gravity in the sensor frame. The
// accelerometer alone gives it only at rest: braking at 1.5 m/s^2 tilts the
// specific force by 0.15 rad, and the floor 40 m ahead then looks 6 m high (the
// corridor check finds it an obstacle). GravityFilter is a complementary filter
// (Mahony et al. 2008, the gravity vector only): the up direction is carried along
// by the gyro's rotation between samples and pulled towards the accelerometer's
// direction with a time constant, while an integral term estimates the gyro's bias.
// Rotations are followed at once, a transient acceleration moves the estimate by
// a fraction of its tilt only. Plain math, one filter per IMU stream.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

namespace flisp::ugv {

struct GravityFilterParams {
  /// The accelerometer pulls the up direction towards its own with this time
  /// constant (1 / Mahony's k_P); 0 passes the accelerometer through unfiltered
  /// (the prototype: roll and pitch from each sample).
  double time_constant_s = 5.0;
  /// The gyro bias estimate converges with this time constant (Mahony's
  /// k_I = k_P / bias_time_constant_s).
  double bias_time_constant_s = 20.0;
  /// A gap between samples longer than this restarts the filter from the sample.
  double max_gap_s = 0.5;

  std::string validate() const;  ///< "" or the first problem, naming the field
};

class GravityFilter {
 public:
  explicit GravityFilter(const GravityFilterParams& params);

  /// One IMU sample at t_s: specific force [m/s^2] and angular rate [rad/s], both
  /// in the IMU's frame. The first sample, a sample not after the previous one or
  /// one more than max_gap_s after it starts the filter afresh from its own
  /// direction. Non-finite or zero samples are ignored.
  void update(double t_s, const Eigen::Vector3d& specific_force,
              const Eigen::Vector3d& angular_rate);

  /// The specific force the accelerometer would read at rest now: the filtered up
  /// direction times the last sample's magnitude (so a reading in g, not m/s^2,
  /// stays recognisable). Before any sample: zero.
  Eigen::Vector3d specific_force() const;
  Eigen::Vector3d gyro_bias() const { return bias_; }
  void reset();

 private:
  GravityFilterParams params_;
  std::optional<double> last_t_s_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();  ///< unit, IMU frame
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double magnitude_ = 0.0;
};

}  // namespace flisp::ugv

#include "components/sim_ugv/sim_ugv_params.h"

#include "components/sim_ugv/body_plane.h"

namespace flisp::sim {
namespace {
// Slightly above pi, so that a YAML pi (3.141592653589793) is allowed.
constexpr double kPi = 3.1416;
}  // namespace

void SimUgvParams::declare(core::ParameterDeclaration& d) {
  d.field("world", world, "world file (docs/worlds.md)").non_empty();
  d.field("seed", model.seed, "seed of every random error; the same seed repeats a run");
  d.field("start.override", start_override,
          "start at start.* instead of the world file's ugv_start");
  d.field("start.station_m", start_station_m, "start station along the centreline [m]")
      .range(0.0, 1e6);
  d.field("start.lateral_m", start_lateral_m, "start offset from the centreline, left + [m]")
      .range(-50.0, 50.0);
  d.field("start.heading_rad", start_heading_rad,
          "start heading relative to the centreline (pi: facing the start) [rad]")
      .range(-kPi, kPi);

  d.field("body.length_m", model.length_m, "wheel base and body length [m]").range(0.1, 10.0);
  d.field("body.width_m", model.width_m, "track and body width [m]").range(0.1, 10.0);
  d.field("body.height_m", model.height_m, "body height above the floor [m]").range(0.1, 10.0);
  d.field("body.ground_clearance_m", model.ground_clearance_m,
          "underside of the collision body above the floor [m]")
      .range(0.0, 5.0);
  d.field("limits.max_speed_mps", model.max_speed_mps, "forward speed limit [m/s]")
      .range(0.01, 20.0);
  d.field("limits.max_reverse_speed_mps", model.max_reverse_speed_mps, "reverse speed limit [m/s]")
      .range(0.0, 20.0);
  d.field("limits.max_accel_mps2", model.max_accel_mps2, "speeding up [m/s^2]").range(0.01, 50.0);
  d.field("limits.max_brake_mps2", model.max_brake_mps2, "slowing down and braking [m/s^2]")
      .range(0.01, 50.0);
  d.field("limits.max_yaw_rate_rps", model.max_yaw_rate_rps, "yaw rate limit [rad/s]")
      .range(0.01, 10.0);
  d.field("steering.time_constant_s", model.steering_time_constant_s,
          "first-order lag of the yaw rate behind its setpoint [s]")
      .range(0.01, 10.0);
  d.field("steering.rate_limit_rps2", model.steering_rate_limit_rps2,
          "largest change of the yaw rate [rad/s^2]")
      .range(0.01, 100.0);
  d.field("command_timeout_s", model.command_timeout_s,
          "a setpoint older than this (by its stamp) brakes the vehicle to a stop [s]")
      .range(0.01, 60.0);
  d.field("slip.lateral_ratio", model.lateral_slip_ratio,
          "on water: sigma of the sideways drift per m/s of speed and unit patch slip")
      .range(0.0, 2.0);
  d.field("slip.lateral_time_constant_s", model.lateral_slip_time_constant_s,
          "correlation time of the sideways drift [s]")
      .range(0.01, 60.0);

  d.field("imu.rate_hz", imu_rate_hz, "IMU sample rate, also the physics step [Hz]")
      .range(100.0, 1000.0);
  d.field("imu.mount.x_m", mount_x_m, "IMU (LiDAR) origin in base_link, forward [m]")
      .range(-10.0, 10.0);
  d.field("imu.mount.y_m", mount_y_m, "IMU origin in base_link, left [m]").range(-10.0, 10.0);
  d.field("imu.mount.z_m", mount_z_m, "IMU origin in base_link, up from the floor [m]")
      .range(-10.0, 10.0);
  d.field("imu.mount.roll_rad", mount_roll_rad,
          "IMU frame in base_link, R = Rz(yaw) Ry(pitch) Rx(roll) [rad]")
      .range(-kPi, kPi);
  d.field("imu.mount.pitch_rad", mount_pitch_rad, "as roll_rad [rad]").range(-kPi, kPi);
  d.field("imu.mount.yaw_rad", mount_yaw_rad, "as roll_rad [rad]").range(-kPi, kPi);
  d.field("imu.accel_noise_mps2", imu.accel_noise_mps2,
          "accelerometer white noise, sigma per sample [m/s^2]")
      .range(0.0, 10.0);
  d.field("imu.gyro_noise_rps", imu.gyro_noise_rps, "gyro white noise, sigma per sample [rad/s]")
      .range(0.0, 1.0);
  d.field("imu.accel_bias_mps2", imu.accel_bias_mps2, "accelerometer turn-on bias, sigma [m/s^2]")
      .range(0.0, 10.0);
  d.field("imu.gyro_bias_rps", imu.gyro_bias_rps, "gyro turn-on bias, sigma [rad/s]")
      .range(0.0, 1.0);
  d.field("imu.accel_bias_walk_mps2_per_sqrt_s", imu.accel_bias_walk_mps2_per_sqrt_s,
          "accelerometer bias random walk [m/s^2/sqrt(s)]")
      .range(0.0, 1.0);
  d.field("imu.gyro_bias_walk_rps_per_sqrt_s", imu.gyro_bias_walk_rps_per_sqrt_s,
          "gyro bias random walk [rad/s/sqrt(s)]")
      .range(0.0, 1.0);
  d.field("imu.vibration.accel_mps2_per_mps", imu.vibration_accel_mps2_per_mps,
          "vibration amplitude of the specific force per m/s of wheel speed [m/s^2 per m/s]")
      .range(0.0, 20.0);
  d.field("imu.vibration.gyro_rps_per_mps", imu.vibration_gyro_rps_per_mps,
          "vibration amplitude of the angular rate per m/s of wheel speed [rad/s per m/s]")
      .range(0.0, 5.0);
  d.field("imu.vibration.frequency_hz", imu.vibration_frequency_hz, "vibration frequency [Hz]")
      .range(0.0, 500.0);

  d.field("odometry.rate_hz", odometry_rate_hz, "odometry publish rate [Hz]").range(1.0, 1000.0);
  d.field("odometry.encoder_scale_error", odometry.encoder_scale_error,
          "encoder speed / true wheel speed - 1")
      .range(-0.5, 0.5);
  d.field("odometry.xy_sigma_per_sqrt_m", odometry.xy_sigma_per_sqrt_m,
          "reported x, y sigma after 1 m; the variance grows with distance [m]")
      .range(0.0, 10.0);
  d.field("odometry.yaw_sigma_per_sqrt_m", odometry.yaw_sigma_per_sqrt_m,
          "reported yaw sigma after 1 m [rad]")
      .range(0.0, 10.0);

  d.field("ground_truth.rate_hz", ground_truth_rate_hz, "ground-truth odometry rate [Hz]")
      .range(50.0, 1000.0);
  d.field("progress.rate_hz", progress_rate_hz, "tunnel progress rate [Hz]").range(0.1, 1000.0);
  d.field("centreline.rate_hz", centreline_rate_hz, "true centreline publish rate [Hz]")
      .range(0.1, 100.0);
  d.field("centreline.ahead_m", centreline_ahead_m, "length of the centreline published [m]")
      .range(1.0, 10000.0);
  d.field("centreline.spacing_m", centreline_spacing_m, "distance between its points [m]")
      .range(0.01, 100.0);

  d.field("frames.world", world_frame, "world frame of ground truth").non_empty();
  d.field("frames.odom", odom_frame, "frame of the drifting odometry").non_empty();
  d.field("frames.base", base_frame, "vehicle body frame (FLU, origin on the floor)").non_empty();
  d.field("frames.imu", imu_frame, "IMU frame (the LiDAR's)").non_empty();
}

std::string SimUgvParams::validate() const {
  if (model.ground_clearance_m >= model.height_m) {
    return "body.ground_clearance_m must be below body.height_m";
  }
  if (imu.vibration_frequency_hz >= imu_rate_hz / 2.0) {
    return "imu.vibration.frequency_hz must be below half of imu.rate_hz (aliasing)";
  }
  for (const auto& [name, rate] :
       {std::pair<const char*, double>{"odometry.rate_hz", odometry_rate_hz},
        {"ground_truth.rate_hz", ground_truth_rate_hz},
        {"progress.rate_hz", progress_rate_hz},
        {"centreline.rate_hz", centreline_rate_hz}}) {
    if (rate > imu_rate_hz) return std::string(name) + " must not exceed imu.rate_hz";
  }
  if (centreline_spacing_m > centreline_ahead_m) {
    return "centreline.spacing_m must not exceed centreline.ahead_m";
  }
  return "";
}

ImuMount SimUgvParams::mount() const {
  return {{mount_x_m, mount_y_m, mount_z_m},
          body_rotation(mount_yaw_rad, mount_pitch_rad, mount_roll_rad)};
}

}  // namespace flisp::sim

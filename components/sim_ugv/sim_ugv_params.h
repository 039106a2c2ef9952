// Parameters of the sim/ugv component (docs/components/sim_ugv.md): the world,
// the vehicle model, its IMU and odometry errors, output rates and frames.
#pragma once

#include <string>

#include "components/sim_ugv/imu_model.h"
#include "components/sim_ugv/ugv_model.h"
#include "components/sim_ugv/wheel_odometry.h"
#include "core/parameters.h"

namespace flisp::sim {

struct SimUgvParams {
  std::string world;
  bool start_override = false;  ///< else the world file's ugv_start
  double start_station_m = 0.0;
  double start_lateral_m = 0.0;
  double start_heading_rad = 0.0;
  UgvModelParams model;
  double imu_rate_hz = 100.0;  ///< also the physics step
  double mount_x_m = 0.3;      ///< the LiDAR (with its IMU) forward on top of the 1.0 m body
  double mount_y_m = 0.0;
  double mount_z_m = 1.1;
  double mount_roll_rad = 0.0;
  double mount_pitch_rad = 0.0;
  double mount_yaw_rad = 0.0;
  ImuErrors imu;
  WheelOdometryErrors odometry;
  double odometry_rate_hz = 50.0;
  double ground_truth_rate_hz = 100.0;
  double progress_rate_hz = 10.0;
  double centreline_rate_hz = 2.0;
  double centreline_ahead_m = 60.0;
  double centreline_spacing_m = 1.0;
  std::string world_frame = "world";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string imu_frame = "os_imu";

  void declare(core::ParameterDeclaration& d);
  std::string validate() const;

  ImuMount mount() const;
};

}  // namespace flisp::sim

// Parameters of sim/os1_lidar, grouped as in the deployment file, and the
// sensor model's configuration they make.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/sim_lidar/os1_model.h"
#include "core/parameters.h"

namespace flisp::sim {

struct Os1LidarParams {
  std::string world;
  uint32_t columns = 1024;
  double rate_hz = 10.0;
  std::string frame_id = "os_lidar";
  uint64_t seed = 1;
  uint32_t threads = 1;
  // Mount: the LiDAR frame in the vehicle's base frame (sim/ugv's default:
  // 0.3 m forward on top of its 1.0 m body). R = Rz(yaw) Ry(pitch) Rx(roll).
  double mount_x_m = 0.3, mount_y_m = 0.0, mount_z_m = 1.1;
  double mount_roll_rad = 0.0, mount_pitch_rad = 0.0, mount_yaw_rad = 0.0;
  std::vector<double> altitudes_deg = BeamIntrinsics::os1_64_gen1().altitudes_deg;
  std::vector<double> azimuth_offsets_deg = BeamIntrinsics::os1_64_gen1().azimuth_offsets_deg;
  double min_range_m = 0.8, max_range_m = 120.0;
  double noise_near_m = 0.015, noise_far_m = 0.03;
  double dropout_probability = 0.001;
  // The vehicle's own body (sim/ugv's 1.2 x 0.8 x 1.0 m box on the floor).
  std::vector<double> blind_spot_centre_m{0.0, 0.0, 0.5};
  std::vector<double> blind_spot_half_extents_m{0.6, 0.4, 0.5};
  std::vector<double> uav_half_extents_m{0.3, 0.3, 0.125};
  bool udp_enabled = false;
  std::string udp_host = "127.0.0.1";
  uint32_t udp_lidar_port = 7502;

  void declare(core::ParameterDeclaration& d);
  std::string validate() const;
  Os1Config model_config() const;
};

}  // namespace flisp::sim

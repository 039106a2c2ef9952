#include "components/sim_lidar/component/os1_lidar_params.h"

#include <cmath>

#include <Eigen/Geometry>

namespace flisp::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
}  // namespace

void Os1LidarParams::declare(core::ParameterDeclaration& d) {
  d.field("world", world, "world file (docs/worlds.md) whose mesh the LiDAR scans").non_empty();
  d.field("columns", columns, "columns per sweep: 512, 1024 or 2048").range(512, 2048);
  d.field("rate_hz", rate_hz, "sweeps per second: 10 or 20 (2048 columns: 10 only)")
      .range(10.0, 20.0);
  d.field("frame_id", frame_id, "frame of the published cloud").non_empty();
  d.field("seed", seed, "noise and dropouts: the same seed gives the same scans");
  d.field("threads", threads,
          "ray-casting threads for each sweep (the scans do not depend on it; in lock-step "
          "nothing else runs while a sweep is cast, so 2 uses a second core)")
      .range(1, 64);
  d.field("mount.x_m", mount_x_m, "LiDAR origin in the vehicle's base frame, forward [m]")
      .range(-10.0, 10.0);
  d.field("mount.y_m", mount_y_m, "LiDAR origin in the base frame, left [m]").range(-10.0, 10.0);
  d.field("mount.z_m", mount_z_m, "LiDAR origin in the base frame, up [m]").range(-10.0, 10.0);
  d.field("mount.roll_rad", mount_roll_rad, "LiDAR frame in the base frame, R = Rz(yaw) Ry(pitch) Rx(roll) [rad]")
      .range(-kPi, kPi);
  d.field("mount.pitch_rad", mount_pitch_rad, "as roll_rad [rad]").range(-kPi, kPi);
  d.field("mount.yaw_rad", mount_yaw_rad, "as roll_rad [rad]").range(-kPi, kPi);
  d.field("beams.altitudes_deg", altitudes_deg,
          "beam altitudes, the unit's beam_intrinsics (default: Gen-1 design) [deg]")
      .range(-90.0, 90.0)
      .size(64);
  d.field("beams.azimuth_offsets_deg", azimuth_offsets_deg,
          "beam azimuth offsets from the encoder angle [deg]")
      .range(-45.0, 45.0)
      .size(64);
  d.field("range.min_m", min_range_m, "nearer returns are reported as none [m]").range(0.0, 10.0);
  d.field("range.max_m", max_range_m, "farther returns are reported as none [m]").range(1.0, 1000.0);
  d.field("noise.near_m", noise_near_m, "range noise sigma, near and head-on [m]").range(0.0, 1.0);
  d.field("noise.far_m", noise_far_m, "range noise sigma at max range or grazing [m]").range(0.0, 1.0);
  d.field("dropout.probability", dropout_probability, "chance that any return is lost")
      .range(0.0, 1.0);
  d.field("blind_spot.centre_m", blind_spot_centre_m,
          "centre of the vehicle's body box in the base frame [m]")
      .size(3);
  d.field("blind_spot.half_extents_m", blind_spot_half_extents_m,
          "half size of the body box; rays meeting it return nothing (0 0 0: none) [m]")
      .range(0.0, 10.0)
      .size(3);
  d.field("uav.half_extents_m", uav_half_extents_m, "half size of the UAV's box seen on uav_pose [m]")
      .range(0.01, 5.0)
      .size(3);
  d.field("udp.enabled", udp_enabled, "also send the LEGACY lidar packets over UDP");
  d.field("udp.host", udp_host, "destination of the packets").non_empty();
  d.field("udp.lidar_port", udp_lidar_port, "destination UDP port of the lidar packets")
      .range(1, 65535);
}

std::string Os1LidarParams::validate() const {
  // Sizes are checked field by field; the model's rules (modes, ranges, mount
  // outside the body) only on complete vectors.
  if (altitudes_deg.size() != 64 || azimuth_offsets_deg.size() != 64 ||
      blind_spot_centre_m.size() != 3 || blind_spot_half_extents_m.size() != 3) {
    return "";
  }
  return model_config().problem();
}

Os1Config Os1LidarParams::model_config() const {
  Os1Config config;
  config.columns = static_cast<int>(columns);
  config.rate_hz = rate_hz;
  config.beams = BeamIntrinsics{altitudes_deg, azimuth_offsets_deg};
  config.min_range_m = min_range_m;
  config.max_range_m = max_range_m;
  config.noise_near_m = noise_near_m;
  config.noise_far_m = noise_far_m;
  config.dropout_probability = dropout_probability;
  config.mount.translation() = Eigen::Vector3d(mount_x_m, mount_y_m, mount_z_m);
  config.mount.linear() = (Eigen::AngleAxisd(mount_yaw_rad, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(mount_pitch_rad, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(mount_roll_rad, Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
  config.body_centre = vector3(blind_spot_centre_m);
  config.body_half_extents = vector3(blind_spot_half_extents_m);
  config.seed = seed;
  return config;
}

}  // namespace flisp::sim

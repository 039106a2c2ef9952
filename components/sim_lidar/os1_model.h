// The simulated Ouster OS1-64: one sweep of the spinning sensor cast against a
// world, with the sensor's range limits, noise, dropouts and the blind spot of
// the vehicle carrying it. Produces the scan as the sensor measures it
// (staggered, measurement order), from which os1_cloud.h builds the driver's
// organized cloud and os1_packets.h the LEGACY UDP packets.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/sim_lidar/beam_intrinsics.h"
#include "components/sim_lidar/vehicle_motion.h"
#include "components/sim_raycast/ray_caster.h"

namespace flisp::sim {

struct Os1Config {
  int columns = 1024;    ///< 512, 1024 or 2048
  double rate_hz = 10.0; ///< 10 or 20 (2048 columns: 10 only)
  BeamIntrinsics beams = BeamIntrinsics::os1_64_gen1();
  double min_range_m = 0.8;   ///< nearer returns are reported as none (OS1 datasheet)
  double max_range_m = 120.0;
  /// 1-sigma range noise: near and head-on, and far (max range) or grazing.
  double noise_near_m = 0.015;
  double noise_far_m = 0.03;
  double dropout_probability = 0.0;  ///< of any return, independently
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();  ///< LiDAR frame in the base frame
  /// The vehicle's own body, an axis-aligned box in the base frame; rays that
  /// meet it return nothing. Zero half extents: no body.
  Eigen::Vector3d body_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_half_extents = Eigen::Vector3d::Zero();
  uint64_t seed = 1;

  /// "" when usable, else the first problem, starting with the field's name.
  std::string problem() const;
  double sweep_s() const { return 1.0 / rate_hz; }
};

/// One pixel as the sensor reports it.
struct Os1Return {
  uint32_t range_mm = 0;      ///< 0: no return
  uint16_t reflectivity = 0;  ///< 0-100: Lambertian reflectance in percent
  uint16_t signal = 0;        ///< photons
  uint16_t near_ir = 0;       ///< ambient photons (0: a dark tunnel)
  /// range * direction, in the LiDAR frame at the column's time; NaN when no return.
  Eigen::Vector3f point{std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::quiet_NaN()};
  bool valid() const { return range_mm != 0; }
};

/// One sweep, staggered: measurement m holds what every beam saw at encoder
/// angle 2 pi m / columns, as the sensor sends it.
struct Os1Scan {
  int columns = 0;
  int beams = 0;
  int64_t start_ns = 0;    ///< time of measurement 0 (the cloud's stamp)
  uint16_t frame_id = 0;   ///< sweep counter, wraps
  std::vector<uint32_t> column_offset_ns;  ///< per measurement, from start_ns
  std::vector<Os1Return> returns;          ///< [measurement * beams + beam]

  const Os1Return& at(int beam, int measurement) const {
    return returns[static_cast<std::size_t>(measurement) * beams + beam];
  }
};

class Os1Model {
 public:
  /// Throws std::invalid_argument with config.problem() when not usable.
  explicit Os1Model(Os1Config config);

  /// The sweep starting at start_ns, the `index`-th of the run (its frame id, and
  /// with the seed what its noise is: the same inputs give the same scan).
  Os1Scan scan(const RayCaster& caster, const DynamicScene& scene, const VehicleMotion& vehicle,
               int64_t start_ns, uint64_t index) const;

  const Os1Config& config() const { return config_; }
  /// Unit direction of a pixel in the LiDAR frame.
  const Eigen::Vector3f& direction(int beam, int measurement) const {
    return directions_[static_cast<std::size_t>(measurement) * config_.beams.beams() + beam];
  }
  /// 1-sigma range noise for a return at range_m whose ray meets the surface
  /// at cos_incidence (1: head-on): noise_near_m growing linearly to
  /// noise_far_m as the return weakens, weakness = 1 - (1 - range/max) * cos.
  double range_sigma_m(double range_m, double cos_incidence) const;

 private:
  Os1Config config_;
  std::vector<Eigen::Vector3f> directions_;  // per pixel, measurement-major
  std::vector<float> body_distance_m_;       // per pixel: to the vehicle's own body, or +inf
};

}  // namespace flisp::sim

// One frame of the simulated Mid-70: the rosette's rays cast into the world
// (tunnel mesh, people, the UAV's box) and turned into noisy returns in the
// sensor frame.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "components/sim_gimbal/rosette_pattern.h"
#include "components/sim_raycast/ray_caster.h"

namespace flisp::sim {

struct LivoxParams {
  RosetteParams pattern;
  double frame_rate_hz = 10.0;
  double min_range_m = 0.05;  ///< Mid-70: returns from 5 cm
  double max_range_m = 90.0;  ///< at 10 % reflectivity
  double range_noise_m = 0.02;  ///< std. dev. along the beam
  uint64_t seed = 1;
};

struct LivoxPoint {
  Eigen::Vector3f position;  ///< sensor frame [m]
  float intensity = 0.0f;    ///< Livox-style reflectivity, 0..255
  Surface surface = Surface::kNone;  ///< what was hit (ground truth, for tests)
};

/// Livox-style reflectivity of a surface hit at `cos_incidence` (|cos| of the
/// angle between the beam and the surface normal).
float livox_intensity(Surface surface, float cos_incidence);

class LivoxScanner {
 public:
  explicit LivoxScanner(const LivoxParams& params);

  /// The points fired during frame `frame_index` (frame k: points k*n .. (k+1)*n-1,
  /// n = point_rate / frame_rate), from `world_from_sensor`, against `caster`
  /// and `scene`. Beams that hit nothing or water return nothing. The sensor and
  /// the scene are held still during the frame (0.1 s: a few centimetres at
  /// the vehicles' speeds).
  std::vector<LivoxPoint> scan(uint64_t frame_index, const Eigen::Isometry3d& world_from_sensor,
                               const RayCaster& caster, const DynamicScene& scene) const;

  uint64_t points_per_frame() const { return points_per_frame_; }

 private:
  LivoxParams params_;
  RosettePattern pattern_;
  uint64_t points_per_frame_;
};

}  // namespace flisp::sim

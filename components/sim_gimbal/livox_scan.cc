#include "components/sim_gimbal/livox_scan.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "components/sim_gimbal/seed_mix.h"

namespace flisp::sim {

float livox_intensity(Surface surface, float cos_incidence) {
  // Diffuse reflectivities [%] of what a hydropower tunnel holds; Livox reports
  // calibrated reflectivity, so only the incidence angle modulates it.
  float reflectivity = 0.0f;
  switch (surface) {
    case Surface::kWall: reflectivity = 30.0f; break;     // concrete or shotcrete lining
    case Surface::kFloor: reflectivity = 20.0f; break;    // wet silt
    case Surface::kGate: reflectivity = 45.0f; break;     // painted steel
    case Surface::kPerson: reflectivity = 40.0f; break;   // clothing, hi-vis
    case Surface::kVehicle: reflectivity = 60.0f; break;  // the UAV's plastic and carbon
    case Surface::kWater:
    case Surface::kNone: return 0.0f;
  }
  return std::clamp(reflectivity * std::max(cos_incidence, 0.1f), 0.0f, 255.0f);
}

LivoxScanner::LivoxScanner(const LivoxParams& params)
    : params_(params),
      pattern_(params.pattern),
      points_per_frame_(static_cast<uint64_t>(
          std::llround(params.pattern.point_rate_hz / params.frame_rate_hz))) {}

std::vector<LivoxPoint> LivoxScanner::scan(uint64_t frame_index,
                                           const Eigen::Isometry3d& world_from_sensor,
                                           const RayCaster& caster,
                                           const DynamicScene& scene) const {
  const uint64_t first = frame_index * points_per_frame_;
  const Eigen::Matrix3f rotation = world_from_sensor.linear().cast<float>();
  const Eigen::Vector3f origin = world_from_sensor.translation().cast<float>();
  std::vector<Eigen::Vector3f> directions(points_per_frame_);
  std::vector<Ray> rays(points_per_frame_);
  for (uint64_t i = 0; i < points_per_frame_; ++i) {
    directions[i] = pattern_.direction(first + i);
    rays[i].origin = origin;
    rays[i].direction = rotation * directions[i];
  }
  std::vector<RayHit> hits;
  caster.cast(rays, static_cast<float>(params_.min_range_m),
              static_cast<float>(params_.max_range_m), scene, hits);

  std::mt19937_64 rng(mix_seed(params_.seed, frame_index));
  std::normal_distribution<float> noise(0.0f, static_cast<float>(params_.range_noise_m));
  std::vector<LivoxPoint> points;
  points.reserve(points_per_frame_);
  for (uint64_t i = 0; i < points_per_frame_; ++i) {
    const RayHit& hit = hits[i];
    if (!std::isfinite(hit.distance_m) || hit.surface == Surface::kWater ||
        hit.surface == Surface::kNone) {
      continue;
    }
    const float range = hit.distance_m + noise(rng);
    if (range < params_.min_range_m) continue;
    LivoxPoint p;
    p.position = directions[i] * range;
    p.intensity = livox_intensity(hit.surface, std::abs(hit.normal.dot(rays[i].direction)));
    p.surface = hit.surface;
    points.push_back(p);
  }
  return points;
}

}  // namespace flisp::sim

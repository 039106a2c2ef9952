#include "components/sim_lidar/os1_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/sim_lidar/pixel_random.h"
#include "components/sim_raycast/dynamic_intersect.h"

namespace flisp::sim {

namespace {

// Largest range a LEGACY pixel carries: 20 bits of millimetres.
constexpr double kMaxEncodableRangeM = 1048.575;

// Lambertian reflectance by surface, for reflectivity and signal: wet
// concrete lining and silt are dark, painted steel gates and clothing brighter.
double albedo(Surface surface) {
  switch (surface) {
    case Surface::kWall: return 0.25;
    case Surface::kFloor: return 0.15;
    case Surface::kGate: return 0.5;
    case Surface::kPerson: return 0.6;
    case Surface::kVehicle: return 0.4;
    case Surface::kWater:
    case Surface::kNone: break;
  }
  return 0.0;
}

// Photons of a head-on return from a 100 % reflector at 1 m; with 1/r^2 this
// puts the lining at 10 m near 400 photons, the order a real OS1 reports.
constexpr double kSignalAt1m = 160000.0;

}  // namespace

std::string Os1Config::problem() const {
  if (columns != 512 && columns != 1024 && columns != 2048) {
    return "columns " + std::to_string(columns) + " is not one of 512, 1024, 2048";
  }
  if (rate_hz != 10.0 && rate_hz != 20.0) return "rate_hz must be 10 or 20";
  if (columns == 2048 && rate_hz == 20.0) {
    return "columns 2048 at rate_hz 20 is no OS1 mode (2048 columns run at 10 Hz only)";
  }
  const std::string beam_problem = beams.problem();
  if (!beam_problem.empty()) return "beams: " + beam_problem;
  if (!(min_range_m >= 0.0 && min_range_m < max_range_m && max_range_m <= kMaxEncodableRangeM)) {
    return "range.min_m must be >= 0 and below range.max_m, and range.max_m at most 1048.575 m "
           "(20 bits of mm)";
  }
  if (!(noise_near_m >= 0.0 && noise_far_m >= noise_near_m)) {
    return "noise.near_m must be >= 0 and not above noise.far_m";
  }
  if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0)) {
    return "dropout.probability must be in [0, 1]";
  }
  if ((body_half_extents.array() < 0.0).any()) {
    return "blind_spot.half_extents_m must not be negative";
  }
  const Eigen::Vector3d offset = (mount.translation() - body_centre).cwiseAbs();
  if (body_half_extents.minCoeff() > 0.0 && (offset.array() < body_half_extents.array()).all()) {
    return "blind_spot.half_extents_m put the LiDAR (mount) inside the vehicle's body box; every "
           "ray would be blocked";
  }
  return "";
}

Os1Model::Os1Model(Os1Config config) : config_(std::move(config)) {
  const std::string problem = config_.problem();
  if (!problem.empty()) throw std::invalid_argument("OS1 model: " + problem);
  const std::size_t beams = config_.beams.beams();
  const std::size_t pixels = beams * static_cast<std::size_t>(config_.columns);
  directions_.reserve(pixels);
  body_distance_m_.assign(pixels, std::numeric_limits<float>::infinity());
  const bool has_body = config_.body_half_extents.minCoeff() > 0.0;
  const OrientedBox body{config_.body_centre, Eigen::Matrix3d::Identity(),
                         config_.body_half_extents};
  for (int m = 0; m < config_.columns; ++m) {
    const double encoder = 2.0 * M_PI * m / config_.columns;
    for (std::size_t b = 0; b < beams; ++b) {
      const Eigen::Vector3d direction = config_.beams.direction(b, encoder);
      directions_.push_back(direction.cast<float>());
      if (!has_body) continue;
      // The mount is rigid, so which rays meet the body is the same every scan.
      const Ray ray{config_.mount.translation().cast<float>(),
                    (config_.mount.linear() * direction).cast<float>()};
      RayHit hit;
      hit.distance_m = std::numeric_limits<float>::infinity();
      if (intersect_box(ray, body, 0.0f, hit)) {
        body_distance_m_[directions_.size() - 1] = hit.distance_m;
      }
    }
  }
}

double Os1Model::range_sigma_m(double range_m, double cos_incidence) const {
  const double nearness = 1.0 - std::clamp(range_m / config_.max_range_m, 0.0, 1.0);
  const double weakness = 1.0 - nearness * std::clamp(cos_incidence, 0.0, 1.0);
  return config_.noise_near_m + (config_.noise_far_m - config_.noise_near_m) * weakness;
}

Os1Scan Os1Model::scan(const RayCaster& caster, const DynamicScene& scene,
                       const VehicleMotion& vehicle, int64_t start_ns, uint64_t index) const {
  const int beams = static_cast<int>(config_.beams.beams());
  const int columns = config_.columns;
  Os1Scan scan;
  scan.columns = columns;
  scan.beams = beams;
  scan.start_ns = start_ns;
  scan.frame_id = static_cast<uint16_t>(index & 0xFFFFu);
  scan.column_offset_ns.resize(static_cast<std::size_t>(columns));
  scan.returns.resize(directions_.size());

  // Each measurement from the LiDAR's pose at its own time within the sweep.
  std::vector<Ray> rays(directions_.size());
  const double sweep_ns = config_.sweep_s() * 1e9;
  for (int m = 0; m < columns; ++m) {
    const auto offset = static_cast<uint32_t>(std::llround(sweep_ns * m / columns));
    scan.column_offset_ns[static_cast<std::size_t>(m)] = offset;
    const Eigen::Isometry3d lidar = vehicle.at(start_ns + offset) * config_.mount;
    const Eigen::Vector3f origin = lidar.translation().cast<float>();
    const Eigen::Matrix3f rotation = lidar.linear().cast<float>();
    for (int b = 0; b < beams; ++b) {
      const std::size_t i = static_cast<std::size_t>(m) * beams + b;
      rays[i] = Ray{origin, rotation * directions_[i]};
    }
  }
  // From 0, not min_range: a body nearer than the minimum range still hides
  // what is behind it (and the sensor reports no return for it).
  std::vector<RayHit> hits;
  caster.cast(rays, 0.0f, static_cast<float>(config_.max_range_m), scene, hits);

  for (std::size_t i = 0; i < hits.size(); ++i) {
    const RayHit& hit = hits[i];
    if (!std::isfinite(hit.distance_m) || hit.surface == Surface::kWater) continue;
    if (body_distance_m_[i] <= hit.distance_m) continue;  // the vehicle's own blind spot
    if (hit.distance_m < config_.min_range_m) continue;
    PixelRandom random(config_.seed, index, i);
    if (random.uniform() <= config_.dropout_probability) continue;
    const double cos_incidence = -hit.normal.dot(rays[i].direction);
    const double range_m =
        hit.distance_m + range_sigma_m(hit.distance_m, cos_incidence) * random.normal();
    if (range_m < config_.min_range_m || range_m > config_.max_range_m) continue;

    Os1Return& pixel = scan.returns[i];
    pixel.range_mm = static_cast<uint32_t>(std::lround(range_m * 1000.0));
    pixel.point = directions_[i] * (static_cast<float>(pixel.range_mm) * 0.001f);
    const double a = albedo(hit.surface);
    pixel.reflectivity = static_cast<uint16_t>(std::lround(100.0 * a));
    const double signal =
        kSignalAt1m * a * std::clamp(cos_incidence, 0.0, 1.0) / (range_m * range_m);
    pixel.signal = static_cast<uint16_t>(std::min(65535.0, std::round(signal)));
  }
  return scan;
}

}  // namespace flisp::sim

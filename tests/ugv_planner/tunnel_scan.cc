#include "tests/ugv_planner/tunnel_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace flisp::ugv::test {

namespace {

constexpr double kStandardGravityMps2 = 9.80665;
constexpr double kHitToleranceM = 1e-5;
constexpr float kIntensity = 100.0f;

// Free-space distance bound of the scene: positive inside the tunnel, away from people.
class Scene {
 public:
  explicit Scene(const TunnelScanSpec& spec) : spec_(spec) {
    for (const auto& person : spec.people) {
      const double base =
          floor_height_m(spec, lateral_offset_from_axis_m(spec, {person.x_m, person.y_m, 0.0}));
      bases_.push_back(base);
    }
  }

  double distance(const Eigen::Vector3d& p) const {
    const double u = lateral_offset_from_axis_m(spec_, p);
    double d = spec_.radius_m - std::hypot(u, p.z());  // tube
    if (spec_.flat_floor_height_m > 0.0) {
      d = std::min(d, p.z() - (-spec_.radius_m + spec_.flat_floor_height_m));
    }
    for (std::size_t i = 0; i < spec_.people.size(); ++i) {
      const Person& person = spec_.people[i];
      const double radial = std::hypot(p.x() - person.x_m, p.y() - person.y_m) - person.radius_m;
      const double vertical = std::max(bases_[i] - p.z(), p.z() - (bases_[i] + person.height_m));
      const double outside = radial > 0.0 && vertical > 0.0 ? std::hypot(radial, vertical)
                                                            : std::max(radial, vertical);
      d = std::min(d, outside);
    }
    for (const Gate& gate : spec_.gates) {
      // The wall is the slab minus the opening: max of the slab's bound and the
      // opening's negated bound (a lower bound of the distance: safe to trace).
      const double slab = std::abs(p.x() - gate.x_m) - 0.5 * gate.thickness_m;
      const double floor = floor_height_m(spec_, 0.0);
      const double opening =
          gate.opening_width_m <= 0.0
              ? -std::numeric_limits<double>::infinity()
              : std::max(std::abs(p.y()) - 0.5 * gate.opening_width_m,
                         std::max(floor - p.z(), p.z() - (floor + gate.opening_height_m)));
      d = std::min(d, gate.opening_width_m <= 0.0 ? slab : std::max(slab, -opening));
    }
    return d;
  }

 private:
  const TunnelScanSpec& spec_;
  std::vector<double> bases_;
};

// Distance along the ray to the first surface, or a negative value if none within max_t.
double cast(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
            double max_t) {
  double t = 0.0;
  double previous = 0.0;
  while (t <= max_t) {
    const double s = scene.distance(origin + t * direction);
    if (std::abs(s) < kHitToleranceM) return t;
    if (s < 0.0) {
      double lo = previous, hi = t;  // surface in between: bisect
      for (int i = 0; i < 60 && hi - lo > kHitToleranceM; ++i) {
        const double mid = 0.5 * (lo + hi);
        (scene.distance(origin + mid * direction) > 0.0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    previous = t;
    t += std::max(s, 1e-3 + 1e-3 * t);  // sphere tracing with a floor on the step
  }
  return -1.0;
}

}  // namespace

CloudView TunnelScan::view() const {
  return CloudView::interleaved(xyzi.data(), 4 * sizeof(float), 4 * sizeof(float) * cols, 0,
                                sizeof(float), 2 * sizeof(float), rows, cols, rows > 1);
}

Eigen::Vector3d TunnelScan::specific_force_mps2() const {
  return world_from_lidar.linear().transpose() * Eigen::Vector3d(0.0, 0.0, kStandardGravityMps2);
}

std::size_t TunnelScan::returns() const {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 3 < xyzi.size(); i += 4) {
    if (std::isfinite(xyzi[i])) ++count;
  }
  return count;
}

double lateral_offset_from_axis_m(const TunnelScanSpec& spec, const Eigen::Vector3d& p) {
  if (spec.curve_radius_m <= 0.0 || p.x() <= spec.curve_start_x_m) return p.y();
  const double rho = spec.curve_radius_m;
  if (spec.curve_left) return rho - std::hypot(p.x() - spec.curve_start_x_m, p.y() - rho);
  return std::hypot(p.x() - spec.curve_start_x_m, p.y() + rho) - rho;
}

double floor_height_m(const TunnelScanSpec& spec, double lateral) {
  const double r = spec.radius_m;
  const double invert = -std::sqrt(std::max(0.0, r * r - lateral * lateral));
  if (spec.flat_floor_height_m > 0.0) return std::max(invert, -r + spec.flat_floor_height_m);
  return invert;
}

TunnelScan make_tunnel_scan(const TunnelScanSpec& spec) {
  TunnelScan scan;
  scan.rows = spec.rows;
  scan.cols = spec.cols;
  scan.xyzi.assign(4 * spec.rows * spec.cols, std::numeric_limits<float>::quiet_NaN());
  const Eigen::Vector3d origin(0.0, spec.lateral_offset_m,
                               floor_height_m(spec, spec.lateral_offset_m) + spec.sensor_height_m);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(spec.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(spec.pitch_rad, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(spec.roll_rad, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  scan.world_from_lidar.linear() = rotation;
  scan.world_from_lidar.translation() = origin;

  const Scene scene(spec);
  std::mt19937 random(spec.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double fov = spec.vertical_fov_deg * M_PI / 180.0;
  for (std::size_t r = 0; r < spec.rows; ++r) {
    const double elevation =
        0.5 * fov -
        (spec.rows > 1 ? fov * static_cast<double>(r) / static_cast<double>(spec.rows - 1) : 0.0);
    for (std::size_t c = 0; c < spec.cols; ++c) {
      const double azimuth =
          M_PI - 2.0 * M_PI * (static_cast<double>(c) + 0.5) / static_cast<double>(spec.cols);
      const Eigen::Vector3d beam(std::cos(elevation) * std::cos(azimuth),
                                 std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      const Eigen::Vector3d direction = rotation * beam;
      double t = cast(scene, origin, direction, spec.max_range_m);
      // Draw the random numbers for every beam, so artefacts do not shift the sequence.
      const double n = noise(random);
      const double u = uniform(random);
      if (t < 0.0) continue;
      const Eigen::Vector3d hit = origin + t * direction;
      bool lost = t < spec.min_range_m || t < spec.blind_range_m || u < spec.dropout_probability;
      for (const auto& hole : spec.holes) {
        if (hit.x() >= hole.x_min_m && hit.x() <= hole.x_max_m && hit.y() >= hole.y_min_m &&
            hit.y() <= hole.y_max_m && hit.z() < origin.z() - 0.5) {
          lost = true;
        }
      }
      if (lost) continue;
      t += spec.range_noise_m * n;
      const Eigen::Vector3f point = (t * beam).cast<float>();
      float* out = &scan.xyzi[4 * (r * spec.cols + c)];
      out[0] = point.x();
      out[1] = point.y();
      out[2] = point.z();
      out[3] = kIntensity;
    }
  }
  return scan;
}

TunnelScan unorganized(const TunnelScan& scan, std::uint32_t seed) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < scan.rows * scan.cols; ++i) {
    if (std::isfinite(scan.xyzi[4 * i])) order.push_back(i);
  }
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  TunnelScan out;
  out.rows = 1;
  out.cols = order.size();
  out.world_from_lidar = scan.world_from_lidar;
  out.xyzi.reserve(4 * order.size());
  for (const std::size_t i : order) {
    out.xyzi.insert(out.xyzi.end(), scan.xyzi.begin() + static_cast<std::ptrdiff_t>(4 * i),
                    scan.xyzi.begin() + static_cast<std::ptrdiff_t>(4 * i + 4));
  }
  return out;
}

}  // namespace flisp::ugv::test

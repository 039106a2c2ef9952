#include "components/ugv_planner/attitude_estimation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <Eigen/Eigenvalues>

namespace flisp::ugv {

namespace {

// Organized scans: the crop is tested on every kCropRowStride-th row and
// kCropColStride-th column (an eighth of a 64 x 1024 scan, ~800 wall points).
constexpr std::size_t kCropRowStride = 2;
constexpr std::size_t kCropColStride = 4;
// Points closer than this horizontally are the vehicle, not the walls.
constexpr double kMinCropHorizontalRangeM = 0.5;
// A normal needs at least this many neighbourhood points (centre included).
constexpr std::size_t kMinNormalNeighbours = 6;
// The summed wall normal must be at least this horizontal to carry a yaw.
constexpr double kMinHorizontalFraction = 0.5;
// The circle fit needs at least this many points.
constexpr std::size_t kMinCrossSectionPoints = 20;
// After the first circle fit, points farther than max(3 rms, this) are dropped.
constexpr double kCrossSectionInlierFloorM = 0.1;

struct CovarianceAccumulator {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  std::size_t count = 0;

  void add(const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - origin;
    sum += d;
    sum_outer.noalias() += d * d.transpose();
    ++count;
  }
  // Normal (unit, smallest-eigenvalue eigenvector) and surface curvature.
  bool normal(Eigen::Vector3d* normal, double* curvature) const {
    if (count < kMinNormalNeighbours) return false;
    const double n = static_cast<double>(count);
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d covariance = sum_outer / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariance);
    const Eigen::Vector3d values = solver.eigenvalues();
    const double total = values.sum();
    if (!(total > 0.0) || !values.allFinite()) return false;
    *normal = solver.eigenvectors().col(0).normalized();
    *curvature = std::max(0.0, values(0)) / total;
    return normal->allFinite();
  }
};

bool finite(const Eigen::Vector3f& p) { return p.allFinite(); }

// Evenly spread picks of `wanted` out of `available`.
std::vector<std::size_t> even_picks(std::size_t available, std::size_t wanted) {
  std::vector<std::size_t> picks;
  const std::size_t count = std::min(available, wanted);
  picks.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    picks.push_back((2 * k + 1) * available / (2 * count));
  }
  return picks;
}

// A uniform hash grid over the crop points, for radius searches in unorganized clouds.
class CropGrid {
 public:
  CropGrid(const std::vector<Eigen::Vector3f>& points, double cell_m)
      : points_(points), inverse_cell_(1.0 / cell_m) {
    entries_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      entries_.push_back({key(cell_of(points[i].cast<double>())), static_cast<std::uint32_t>(i)});
    }
    std::sort(entries_.begin(), entries_.end());
  }

  // The (squared distance, index) of points within radius_m of p.
  void within(const Eigen::Vector3d& p, double radius_m,
              std::vector<std::pair<double, std::uint32_t>>* out) const {
    out->clear();
    const Eigen::Vector3i centre = cell_of(p);
    const double radius_sq = radius_m * radius_m;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int64_t k = key(centre + Eigen::Vector3i(dx, dy, dz));
          auto range = std::equal_range(
              entries_.begin(), entries_.end(), std::pair<std::int64_t, std::uint32_t>{k, 0},
              [](const auto& a, const auto& b) { return a.first < b.first; });
          for (auto it = range.first; it != range.second; ++it) {
            const double d_sq = (points_[it->second].cast<double>() - p).squaredNorm();
            if (d_sq <= radius_sq) out->push_back({d_sq, it->second});
          }
        }
      }
    }
  }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const {
    return (p * inverse_cell_).array().floor().cast<int>();
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    constexpr std::int64_t kOffset = 1 << 20;
    constexpr std::int64_t kMask = (1 << 21) - 1;
    return (((c.x() + kOffset) & kMask) << 42) | (((c.y() + kOffset) & kMask) << 21) |
           ((c.z() + kOffset) & kMask);
  }

  const std::vector<Eigen::Vector3f>& points_;
  double inverse_cell_;
  std::vector<std::pair<std::int64_t, std::uint32_t>> entries_;
};

// Algebraic (Kasa) circle fit to 2D points: min sum (u^2 + v^2 + D u + E v + F)^2.
struct Circle {
  bool ok = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};
Circle fit_circle(const std::vector<Eigen::Vector2d>& points) {
  Circle circle;
  if (points.size() < 3) return circle;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    normal.noalias() += row * row.transpose();
    rhs -= row * d.squaredNorm();
  }
  const Eigen::Vector3d s = normal.ldlt().solve(rhs);
  if (!s.allFinite()) return circle;
  const Eigen::Vector2d centre(-0.5 * s(0), -0.5 * s(1));
  const double radius_sq = centre.squaredNorm() - s(2);
  if (!(radius_sq > 0.0)) return circle;
  circle.ok = true;
  circle.centre = centre + mean;
  circle.radius = std::sqrt(radius_sq);
  return circle;
}

}  // namespace

RollPitch roll_pitch_from_specific_force(const Eigen::Vector3d& f) {
  RollPitch rp;
  rp.roll_rad = std::atan2(f.y(), f.z());
  rp.pitch_rad = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  rp.level_from_lidar = Eigen::AngleAxisd(rp.pitch_rad, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(rp.roll_rad, Eigen::Vector3d::UnitX());
  return rp;
}

WallCrop crop_walls(const CloudView& cloud, const Eigen::Quaterniond& level_from_lidar,
                    const AttitudeParams& params) {
  WallCrop crop;
  if (cloud.empty() || !cloud.check().empty()) return crop;
  const Eigen::Matrix3f rotation = level_from_lidar.toRotationMatrix().cast<float>();
  const float half_length = static_cast<float>(params.wall_crop_half_length_m);
  const float tan_min_elevation = static_cast<float>(std::tan(params.wall_crop_min_elevation_rad));
  const auto max_wall_distance = static_cast<float>(params.tunnel_diameter_max_m);
  auto consider = [&](const Eigen::Vector3f& p, std::size_t index) {
    if (!std::isfinite(p.squaredNorm())) return;
    const Eigen::Vector3f level = rotation * p;
    if (std::abs(level.x()) > half_length) return;
    // sqrt, not hypot: hypotf's overflow care costs ~20 ns a call here, and
    // coordinates in metres cannot overflow a float square.
    const float horizontal = std::sqrt(level.x() * level.x() + level.y() * level.y());
    if (horizontal < kMinCropHorizontalRangeM) return;
    // The walls of the widest tunnel we accept lie within its diameter of the
    // sensor; farther points (1e10 m from a corrupt file) would overflow the
    // unorganized path's grid cells.
    if (horizontal > max_wall_distance || std::abs(level.z()) > max_wall_distance) return;
    if (level.z() < tan_min_elevation * horizontal) return;
    crop.points_level.push_back(level);
    if (cloud.is_grid()) crop.grid_index.push_back(static_cast<std::uint32_t>(index));
  };
  if (cloud.is_grid()) {
    for (std::size_t r = 0; r < cloud.rows; r += kCropRowStride) {
      for (std::size_t c = 0; c < cloud.cols; c += kCropColStride) {
        consider(cloud.at(r, c), r * cloud.cols + c);
      }
    }
  } else {
    cloud.for_each(consider);
  }
  return crop;
}

std::vector<SurfaceNormal> estimate_wall_normals(const CloudView& cloud, const WallCrop& crop,
                                                 const Eigen::Quaterniond& level_from_lidar,
                                                 const AttitudeParams& params) {
  std::vector<SurfaceNormal> normals;
  const std::vector<std::size_t> picks =
      even_picks(crop.points_level.size(), params.wall_normal_samples);
  normals.reserve(picks.size());
  auto keep = [&normals](Eigen::Vector3d normal_level, double curvature) {
    if (normal_level.y() < 0.0) normal_level = -normal_level;  // towards +y, both walls alike
    normals.push_back({normal_level, curvature});
  };

  if (cloud.is_grid() && crop.grid_index.size() == crop.points_level.size()) {
    // Organized: the grid window around each sample, in LiDAR coordinates.
    const long radius = static_cast<long>(params.normal_window_radius_cells);
    const long step = static_cast<long>(params.normal_window_step_cells);
    const double max_distance_sq =
        params.normal_max_neighbour_distance_m * params.normal_max_neighbour_distance_m;
    const long rows = static_cast<long>(cloud.rows);
    const long cols = static_cast<long>(cloud.cols);
    for (const std::size_t pick : picks) {
      const long r0 = static_cast<long>(crop.grid_index[pick] / cloud.cols);
      const long c0 = static_cast<long>(crop.grid_index[pick] % cloud.cols);
      CovarianceAccumulator acc;
      acc.origin =
          cloud.at(static_cast<std::size_t>(r0), static_cast<std::size_t>(c0)).cast<double>();
      for (long dr = -radius; dr <= radius; ++dr) {
        const long r = r0 + dr * step;
        if (r < 0 || r >= rows) continue;
        for (long dc = -radius; dc <= radius; ++dc) {
          const long c = c0 + dc * step;
          if (c < 0 || c >= cols) continue;
          const Eigen::Vector3f q =
              cloud.at(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
          if (!finite(q)) continue;
          const Eigen::Vector3d qd = q.cast<double>();
          if ((qd - acc.origin).squaredNorm() > max_distance_sq) continue;
          acc.add(qd);
        }
      }
      Eigen::Vector3d normal;
      double curvature = 0.0;
      if (acc.normal(&normal, &curvature)) keep(level_from_lidar * normal, curvature);
    }
    return normals;
  }

  // Unorganized: the nearest crop points within normal_radius_m.
  const CropGrid grid(crop.points_level, params.normal_radius_m);
  std::vector<std::pair<double, std::uint32_t>> near;
  for (const std::size_t pick : picks) {
    const Eigen::Vector3d p = crop.points_level[pick].cast<double>();
    grid.within(p, params.normal_radius_m, &near);
    if (near.size() > params.normal_neighbours) {
      std::nth_element(near.begin(),
                       near.begin() + static_cast<std::ptrdiff_t>(params.normal_neighbours),
                       near.end());
      near.resize(params.normal_neighbours);
    }
    CovarianceAccumulator acc;
    acc.origin = p;
    for (const auto& entry : near) acc.add(crop.points_level[entry.second].cast<double>());
    Eigen::Vector3d normal;
    double curvature = 0.0;
    if (acc.normal(&normal, &curvature)) keep(normal, curvature);
  }
  return normals;
}

double yaw_from_wall_normal(const Eigen::Vector3d& wall_normal_level) {
  const Eigen::Vector3d n =
      Eigen::Vector3d(wall_normal_level.x(), wall_normal_level.y(), 0.0).normalized();
  const Eigen::Vector3d v = Eigen::Vector3d::UnitZ().cross(n);  // backward tunnel axis
  const double magnitude =
      M_PI - std::acos(std::clamp(Eigen::Vector3d::UnitX().dot(v), -1.0, 1.0));  // Eq. (1)
  return v.y() >= 0.0 ? magnitude : -magnitude;
}

WallYaw yaw_from_wall_normals(std::vector<SurfaceNormal> normals, const AttitudeParams& params) {
  WallYaw yaw;
  yaw.normals_estimated = normals.size();
  if (normals.size() < params.wall_min_normals) {
    std::ostringstream out;
    out << "only " << normals.size() << " wall normals beside the LiDAR (need "
        << params.wall_min_normals << "); yaw taken as 0";
    yaw.reason = out.str();
    return yaw;
  }
  const std::size_t used = std::min(params.wall_normals_used, normals.size());
  std::nth_element(
      normals.begin(), normals.begin() + static_cast<std::ptrdiff_t>(used - 1), normals.end(),
      [](const SurfaceNormal& a, const SurfaceNormal& b) { return a.curvature < b.curvature; });
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < used; ++i) sum += normals[i].normal_level;
  yaw.normals_used = used;
  const double norm = sum.norm();
  if (!(norm > 0.0)) {
    yaw.reason = "the wall normals cancel out; yaw taken as 0";
    return yaw;
  }
  yaw.wall_normal_level = sum / norm;
  const double horizontal = std::hypot(yaw.wall_normal_level.x(), yaw.wall_normal_level.y());
  if (horizontal < kMinHorizontalFraction) {
    std::ostringstream out;
    out << "the summed wall normal is only " << horizontal
        << " horizontal (floor or ceiling, not walls); yaw taken as 0";
    yaw.reason = out.str();
    return yaw;
  }
  yaw.yaw_rad = yaw_from_wall_normal(yaw.wall_normal_level);
  yaw.valid = true;
  return yaw;
}

Eigen::Quaterniond fuse_yaw(const Eigen::Quaterniond& level_from_lidar, double yaw_rad) {
  const Eigen::Quaterniond turn(std::cos(0.5 * yaw_rad), 0.0, 0.0, std::sin(0.5 * yaw_rad));
  return (turn * level_from_lidar).normalized();  // Eq. (2)
}

TunnelCrossSection fit_tunnel_cross_section(const WallCrop& crop, double yaw_rad,
                                            const AttitudeParams& params) {
  TunnelCrossSection section;
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector2d> points;
  points.reserve(crop.points_level.size());
  for (const auto& p : crop.points_level) {
    const Eigen::Vector3d aligned = turn * p.cast<double>();
    points.emplace_back(aligned.y(), aligned.z());
  }
  auto fail = [&section](const std::string& reason) {
    section.reason = reason;
    return section;
  };
  if (points.size() < kMinCrossSectionPoints) {
    return fail("only " + std::to_string(points.size()) +
                " wall points beside the LiDAR; no tunnel walls in view");
  }
  Circle circle = fit_circle(points);
  if (!circle.ok) return fail("the wall points beside the LiDAR do not fit a circle");
  double sum_sq = 0.0;
  for (const auto& p : points) {
    const double e = (p - circle.centre).norm() - circle.radius;
    sum_sq += e * e;
  }
  const double first_rms = std::sqrt(sum_sq / static_cast<double>(points.size()));
  const double inlier_limit = std::max(3.0 * first_rms, kCrossSectionInlierFloorM);
  std::vector<Eigen::Vector2d> inliers;
  inliers.reserve(points.size());
  for (const auto& p : points) {
    if (std::abs((p - circle.centre).norm() - circle.radius) <= inlier_limit) inliers.push_back(p);
  }
  if (inliers.size() >= kMinCrossSectionPoints) {
    const Circle refit = fit_circle(inliers);
    if (refit.ok) circle = refit;
  }
  sum_sq = 0.0;
  for (const auto& p : inliers) {
    const double e = (p - circle.centre).norm() - circle.radius;
    sum_sq += e * e;
  }
  section.points = inliers.size();
  section.rms_m =
      inliers.empty() ? first_rms : std::sqrt(sum_sq / static_cast<double>(inliers.size()));
  section.centre_y_m = circle.centre.x();
  section.centre_z_m = circle.centre.y();
  section.radius_m = circle.radius;
  std::ostringstream out;
  if (2.0 * circle.radius < params.tunnel_diameter_min_m ||
      2.0 * circle.radius > params.tunnel_diameter_max_m) {
    out << "the walls beside the LiDAR fit a circle of diameter " << 2.0 * circle.radius
        << " m, outside [" << params.tunnel_diameter_min_m << ", " << params.tunnel_diameter_max_m
        << "] m: not a tunnel (open space?) or not in metres";
    return fail(out.str());
  }
  if (section.rms_m > params.cross_section_max_rms_m) {
    out << "the walls beside the LiDAR are " << section.rms_m << " m RMS off a circle (limit "
        << params.cross_section_max_rms_m << " m): not a circular tunnel";
    return fail(out.str());
  }
  if (circle.centre.norm() >= circle.radius) {
    out << "the circle fitted to the walls (centre y " << circle.centre.x() << " m, z "
        << circle.centre.y() << " m, radius " << circle.radius
        << " m) does not contain the LiDAR: not inside a tunnel";
    return fail(out.str());
  }
  section.valid = true;
  return section;
}

AttitudeEstimate estimate_attitude(const CloudView& cloud,
                                   const Eigen::Vector3d& specific_force_mps2,
                                   const AttitudeParams& params) {
  AttitudeEstimate estimate;
  estimate.roll_pitch = roll_pitch_from_specific_force(specific_force_mps2);
  const Eigen::Quaterniond& level = estimate.roll_pitch.level_from_lidar;
  const WallCrop crop = crop_walls(cloud, level, params);
  estimate.crop_points = crop.points_level.size();
  estimate.yaw = yaw_from_wall_normals(estimate_wall_normals(cloud, crop, level, params), params);
  estimate.aligned_from_lidar = fuse_yaw(level, estimate.yaw.yaw_rad);
  estimate.cross_section = fit_tunnel_cross_section(crop, estimate.yaw.yaw_rad, params);
  if (params.tunnel_diameter_m > 0.0) {
    estimate.tunnel_diameter_m = params.tunnel_diameter_m;
  } else if (estimate.cross_section.valid) {
    estimate.tunnel_diameter_m = 2.0 * estimate.cross_section.radius_m;
    estimate.diameter_estimated = true;
  }
  return estimate;
}

}  // namespace flisp::ugv

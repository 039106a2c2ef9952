#include "components/ugv_planner/attitude_estimation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "components/ugv_planner/circle_fit.h"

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

// Normals agree on a wall direction when their horizontal parts are within this
// angle of each other (either sign: a normal is flipped to +y, the direction is
// not). The walls beside the LiDAR turn by less over the crop in any bend the
// worlds allow (2 m along a 60 m radius: 2 deg), a gate face's normal (along the
// tunnel) lies 90 deg off them.
const double kNormalAgreementCos = std::cos(30.0 * M_PI / 180.0);

Eigen::Vector2d horizontal_direction(const Eigen::Vector3d& n) {
  const Eigen::Vector2d h(n.x(), n.y());
  const double length = h.norm();
  return length > 1e-9 ? Eigen::Vector2d(h / length) : Eigen::Vector2d::Zero();
}

// Keeps the normals that agree with the wall direction most normals share and
// returns how many that is. The candidates are the `candidates` lowest-curvature
// normals (the ones eq. (1) sums), the support is counted over all: a plane across
// the tunnel (a gate face) gives low-curvature normals too, and added to the walls'
// they would turn the yaw. Kept normals are signed to point along the chosen one,
// so that walls seen at any yaw add up.
std::size_t keep_agreeing_normals(std::vector<SurfaceNormal>& normals, std::size_t candidates) {
  const std::size_t count = std::min(candidates, normals.size());
  std::nth_element(
      normals.begin(), normals.begin() + static_cast<std::ptrdiff_t>(count - 1), normals.end(),
      [](const SurfaceNormal& a, const SurfaceNormal& b) { return a.curvature < b.curvature; });
  std::vector<Eigen::Vector2d> directions;
  directions.reserve(normals.size());
  for (const SurfaceNormal& n : normals) directions.push_back(horizontal_direction(n.normal_level));
  std::size_t best = 0;
  std::size_t best_support = 0;
  for (std::size_t c = 0; c < count; ++c) {
    std::size_t support = 0;
    for (const Eigen::Vector2d& d : directions) {
      support += std::abs(d.dot(directions[c])) >= kNormalAgreementCos ? 1 : 0;
    }
    if (support > best_support) {
      best = c;
      best_support = support;
    }
  }
  const Eigen::Vector2d reference = directions[best];
  std::size_t kept = 0;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double agreement = directions[i].dot(reference);
    if (std::abs(agreement) < kNormalAgreementCos) continue;
    SurfaceNormal n = normals[i];
    if (agreement < 0.0) n.normal_level = -n.normal_level;
    normals[kept++] = n;
  }
  normals.resize(kept);
  return kept;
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
  auto keep = [&normals](Eigen::Vector3d normal_level, double curvature, std::size_t pick) {
    if (normal_level.y() < 0.0) normal_level = -normal_level;  // towards +y, both walls alike
    normals.push_back({normal_level, curvature, pick});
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
      if (acc.normal(&normal, &curvature)) keep(level_from_lidar * normal, curvature, pick);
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
    if (acc.normal(&normal, &curvature)) keep(normal, curvature, pick);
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
  const std::size_t agreeing = keep_agreeing_normals(normals, params.wall_normals_used);
  if (agreeing < params.wall_min_normals) {
    std::ostringstream out;
    out << "only " << agreeing << " of " << yaw.normals_estimated
        << " wall normals beside the LiDAR agree on one wall direction (need "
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

namespace {

// "" when `circle` can be the tunnel's cross-section seen from inside it, else why not.
std::string cross_section_problem(const Circle& circle, double rms_m,
                                  const AttitudeParams& params) {
  std::ostringstream out;
  if (2.0 * circle.radius < params.tunnel_diameter_min_m ||
      2.0 * circle.radius > params.tunnel_diameter_max_m) {
    out << "the walls beside the LiDAR fit a circle of diameter " << 2.0 * circle.radius
        << " m, outside [" << params.tunnel_diameter_min_m << ", " << params.tunnel_diameter_max_m
        << "] m: not a tunnel (open space?) or not in metres";
  } else if (rms_m > params.cross_section_max_rms_m) {
    out << "the walls beside the LiDAR are " << rms_m << " m RMS off a circle (limit "
        << params.cross_section_max_rms_m << " m): not a circular tunnel";
  } else if (circle.centre.norm() >= circle.radius) {
    out << "the circle fitted to the walls (centre y " << circle.centre.x() << " m, z "
        << circle.centre.y() << " m, radius " << circle.radius
        << " m) does not contain the LiDAR: not inside a tunnel";
  }
  return out.str();
}

// The plain fit: the algebraic circle, refitted once without the points farther
// than max(3 RMS, kCrossSectionInlierFloorM) from it. Fills `section` but for valid.
void plain_cross_section(const std::vector<Eigen::Vector2d>& points, TunnelCrossSection& section) {
  Circle circle = fit_circle(points);
  if (!circle.ok) return;
  const double first_rms = radial_rms_m(points, circle);
  const double inlier_limit = std::max(3.0 * first_rms, kCrossSectionInlierFloorM);
  std::vector<std::uint8_t> inlier(points.size(), 0);
  std::size_t inliers = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    inlier[i] = std::abs((points[i] - circle.centre).norm() - circle.radius) <= inlier_limit;
    inliers += inlier[i];
  }
  if (inliers >= kMinCrossSectionPoints) {
    const Circle refit = fit_circle(points, inlier);
    if (refit.ok) circle = refit;
  }
  section.points = inliers;
  section.rms_m = inliers == 0 ? first_rms : radial_rms_m(points, circle, inlier);
  section.centre_y_m = circle.centre.x();
  section.centre_z_m = circle.centre.y();
  section.radius_m = circle.radius;
}

// The robust fallback (fit_circle_consensus): the circle most crop points lie on,
// within cross_section_inlier_tolerance_m: of the configured diameter (refitted
// within diameter_mismatch_fraction of it), or of any diameter accepted. "" when it is the tunnel's:
// enough of the crop on it (cross_section_min_inlier_fraction), on both sides of
// the axis, and the checks of the plain fit passed.
std::string robust_cross_section(const std::vector<Eigen::Vector2d>& points,
                                 const AttitudeParams& params, TunnelCrossSection& section) {
  ConsensusCircleParams consensus;
  consensus.inlier_tolerance_m = params.cross_section_inlier_tolerance_m;
  consensus.samples = params.cross_section_consensus_samples;
  consensus.fixed_radius_m = 0.5 * params.tunnel_diameter_m;  // 0: estimated
  consensus.min_radius_m = 0.5 * params.tunnel_diameter_min_m;
  consensus.max_radius_m = 0.5 * params.tunnel_diameter_max_m;
  const ConsensusCircle fit = fit_circle_consensus(points, consensus);
  std::ostringstream out;
  if (!fit.circle.ok) {
    out << "no circle around the LiDAR passes through them";
    return out.str();
  }
  if (params.tunnel_diameter_m > 0.0 &&
      std::abs(2.0 * fit.circle.radius - params.tunnel_diameter_m) >
          params.diameter_mismatch_fraction * params.tunnel_diameter_m) {
    out << "the circle most of them lie on has a diameter of " << 2.0 * fit.circle.radius
        << " m, the configured tunnel_diameter_m is " << params.tunnel_diameter_m << " m";
    return out.str();
  }
  const std::size_t left = fit.inliers_high;
  const std::size_t right = fit.inliers_low;
  const double fraction = static_cast<double>(fit.inliers) / static_cast<double>(points.size());
  if (fraction < params.cross_section_min_inlier_fraction ||
      fit.inliers < kMinCrossSectionPoints) {
    out << "at most " << fit.inliers << " of " << points.size() << " lie on one circle (need "
        << params.cross_section_min_inlier_fraction * 100.0 << " %)";
    return out.str();
  }
  if (std::min(left, right) < kMinCrossSectionPoints / 2) {
    out << "the circle most of them lie on has " << left << " on its left and " << right
        << " on its right: one wall only";
    return out.str();
  }
  const std::string problem = cross_section_problem(fit.circle, fit.rms_m, params);
  if (!problem.empty()) return problem;
  section.points = fit.inliers;
  section.rms_m = fit.rms_m;
  section.centre_y_m = fit.circle.centre.x();
  section.centre_z_m = fit.circle.centre.y();
  section.radius_m = fit.circle.radius;
  section.robust = true;
  section.crop_inliers = fit.inlier;
  return "";
}

}  // namespace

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
  section.crop_points = points.size();
  if (points.size() < kMinCrossSectionPoints) {
    section.reason = "only " + std::to_string(points.size()) +
                     " wall points beside the LiDAR; no tunnel walls in view";
    return section;
  }
  plain_cross_section(points, section);
  std::string problem =
      section.radius_m > 0.0
          ? cross_section_problem(Circle{true, {section.centre_y_m, section.centre_z_m},
                                         section.radius_m},
                                  section.rms_m, params)
          : std::string("the wall points beside the LiDAR do not fit a circle");
  if (problem.empty()) {
    section.valid = true;
    return section;
  }
  // Not every crop point is wall: a gate face across the tunnel, a person or the
  // UAV beside the vehicle. Only then the consensus fit (it costs a few times the
  // plain one).
  TunnelCrossSection robust = section;
  const std::string robust_problem = robust_cross_section(points, params, robust);
  if (robust_problem.empty()) {
    robust.valid = true;
    return robust;
  }
  section.reason = problem + "; a robust fit without the points off the walls failed too: " +
                   robust_problem;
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
  const std::vector<SurfaceNormal> normals = estimate_wall_normals(cloud, crop, level, params);
  estimate.yaw = yaw_from_wall_normals(normals, params);
  estimate.cross_section = fit_tunnel_cross_section(crop, estimate.yaw.yaw_rad, params);
  if (estimate.cross_section.valid && estimate.cross_section.robust) {
    // Eq. (1) again, from the normals at wall points only (on the circle), and the
    // cross-section with that yaw.
    std::vector<SurfaceNormal> on_walls;
    on_walls.reserve(normals.size());
    for (const SurfaceNormal& n : normals) {
      if (estimate.cross_section.crop_inliers[n.crop_index] != 0) on_walls.push_back(n);
    }
    const WallYaw wall_yaw = yaw_from_wall_normals(std::move(on_walls), params);
    if (wall_yaw.valid) {
      const TunnelCrossSection refit = fit_tunnel_cross_section(crop, wall_yaw.yaw_rad, params);
      if (refit.valid) {
        estimate.yaw = wall_yaw;
        estimate.cross_section = refit;
      }
    }
  }
  estimate.aligned_from_lidar = fuse_yaw(level, estimate.yaw.yaw_rad);
  if (params.tunnel_diameter_m > 0.0) {
    estimate.tunnel_diameter_m = params.tunnel_diameter_m;
  } else if (estimate.cross_section.valid) {
    estimate.tunnel_diameter_m = 2.0 * estimate.cross_section.radius_m;
    estimate.diameter_estimated = true;
  }
  return estimate;
}

}  // namespace flisp::ugv

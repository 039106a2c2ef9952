#include "components/ugv_planner/lateral_obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The foot of a point may lie this far beyond its segment (the outside of a bend).
constexpr double kMaxOvershoot_m = 1.0;
// Broad-phase margins, well above float rounding (as in obstacle_detection.cc).
constexpr double kPaddingAbsolute_m = 1e-3;
constexpr double kPaddingRelative = 1e-6;
constexpr double kGridCell_m = 1.0;
constexpr std::size_t kMaxGridCells = 4096;

struct Extent {
  double lo = kInf;
  double hi = -kInf;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace

std::string FloorCrossSection::validate() const {
  ParamCheck check("cross_section");
  check.range("radius_m", radius_m, 0.0, 100.0, "m", ParamCheck::open_low);
  // std::to_string ("6.500000"), not ParamCheck::number ("6.5") as elsewhere: kept as it was.
  check.interval(floor_depth_m > 0.0 && floor_depth_m <= radius_m, "floor_depth_m", floor_depth_m,
                 "(0, radius_m = " + std::to_string(radius_m) + "]", "m");
  check.interval(std::abs(path_offset_from_axis_m) < radius_m, "path_offset_from_axis_m",
                 path_offset_from_axis_m, "(-radius_m, radius_m)", "m");
  return check.message();
}

double FloorCrossSection::floor_rise_m(double from_axis_m) const {
  const double chord = radius_m * radius_m - from_axis_m * from_axis_m;
  return std::max(0.0, floor_depth_m - std::sqrt(std::max(0.0, chord)));
}

std::string LateralGatherParams::validate() const {
  ParamCheck check("avoidance");
  check.range("min_height_m", min_height_m, -100.0, 100.0, "m");
  check.interval(max_height_m > min_height_m && max_height_m <= 100.0, "max_height_m", max_height_m,
                 "(min_height_m = " + ParamCheck::number(min_height_m) + ", 100]", "m");
  check.range("min_point_range_m", min_point_range_m, 0.0, 10.0, "m");
  return check.message();
}

std::size_t PathFrame::segment_at(double s_m) const {
  const auto it = std::upper_bound(arc_m.begin(), arc_m.end(), s_m);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - arc_m.begin() - 1));
  return std::min(k, segments.size() - 1);
}

PathFrame make_path_frame(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& up) {
  PathFrame f;
  f.points = path;
  f.up = up.normalized();
  const std::size_t n = path.size();
  f.arc_m.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    f.segments.push_back(segment_box(path[i], path[i + 1], f.up));
    f.arc_m[i + 1] = f.arc_m[i] + f.segments.back().length_m;
  }
  const auto horizontal = [&](const Eigen::Vector3d& a) -> Eigen::Vector3d {
    return a - f.up * f.up.dot(a);
  };
  f.along = n >= 2 ? horizontal(path[n - 1] - path[0]) : Eigen::Vector3d::Zero();
  if (f.along.norm() < 1e-9) f.along = horizontal(Eigen::Vector3d::UnitX());
  if (f.along.norm() < 1e-9) f.along = horizontal(Eigen::Vector3d::UnitY());
  f.along.normalize();
  f.monotone = n >= 2;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(f.along.dot(path[i + 1] - path[i]) > 0.0)) f.monotone = false;

  // Lateral directions: up x (mean direction of the neighbouring segments).
  f.lateral.assign(n, f.up.cross(f.along).normalized());
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    if (i > 0 && f.segments[i - 1].valid) direction += horizontal(f.segments[i - 1].rotation.col(0));
    if (i + 1 < n && f.segments[i].valid) direction += horizontal(f.segments[i].rotation.col(0));
    const Eigen::Vector3d left = f.up.cross(direction);
    if (left.norm() > 1e-9) f.lateral[i] = left.normalized();
  }
  return f;
}

std::vector<LateralObstaclePoint> gather_lateral_obstacles(
    const CloudView& cloud, const PathFrame& frame, const FloorCrossSection& section,
    const LateralGatherParams& params, double arc_min_m, double arc_max_m, double lateral_min_m,
    double lateral_max_m, std::size_t* exact_tests) {
  std::vector<LateralObstaclePoint> out;
  std::size_t tests = 0;
  const bool usable = frame.monotone && !frame.segments.empty() && !cloud.empty() &&
                      cloud.check().empty() && params.validate().empty() &&
                      section.validate().empty() && arc_min_m <= arc_max_m &&
                      lateral_min_m <= lateral_max_m && std::isfinite(arc_min_m) &&
                      std::isfinite(arc_max_m) && std::isfinite(lateral_min_m) &&
                      std::isfinite(lateral_max_m);
  if (!usable) {
    if (exact_tests != nullptr) *exact_tests = 0;
    return out;
  }

  // The floor's rise across the lateral window bounds the heights a point may have.
  const double a = section.path_offset_from_axis_m;
  const double rise_lo = section.floor_rise_m(std::clamp(0.0, a + lateral_min_m, a + lateral_max_m)) -
                         section.floor_rise_m(a);
  const double rise_hi = std::max(section.rise_from_path_m(lateral_min_m),
                                  section.rise_from_path_m(lateral_max_m));
  const double z_lo = params.min_height_m + rise_lo;
  const double z_hi = params.max_height_m + rise_hi;

  // Segments whose arc range meets the window, with the extents of their boxes.
  const Eigen::Vector3d& up = frame.up;
  const Eigen::Vector3d across = up.cross(frame.along);
  std::vector<std::size_t> used;
  std::vector<Extent> along_extent, across_extent, up_extent;
  Extent grid, height;
  double farthest = 0.0;
  for (std::size_t i = 0; i < frame.segments.size(); ++i) {
    const SegmentBox& box = frame.segments[i];
    if (!box.valid) continue;
    if (frame.arc_m[i + 1] + kMaxOvershoot_m < arc_min_m || frame.arc_m[i] - kMaxOvershoot_m > arc_max_m)
      continue;
    Extent e_along, e_across, e_up;
    const Eigen::Vector3d& p0 = frame.points[i];
    for (const double x : {-kMaxOvershoot_m, box.length_m + kMaxOvershoot_m})
      for (const double y : {lateral_min_m, lateral_max_m})
        for (const double z : {z_lo, z_hi}) {
          const Eigen::Vector3d corner = p0 + box.rotation * Eigen::Vector3d(x, y, z);
          e_along.add(corner.dot(frame.along));
          e_across.add(corner.dot(across));
          e_up.add(corner.dot(up));
          farthest = std::max(farthest, corner.norm());
        }
    used.push_back(i);
    along_extent.push_back(e_along);
    across_extent.push_back(e_across);
    up_extent.push_back(e_up);
    grid.add(e_along.lo);
    grid.add(e_along.hi);
    height.add(e_up.lo);
    height.add(e_up.hi);
  }
  if (used.empty()) {
    if (exact_tests != nullptr) *exact_tests = 0;
    return out;
  }
  const double pad = kPaddingAbsolute_m + kPaddingRelative * farthest;
  grid.lo -= pad;
  grid.hi += pad;
  height.lo -= pad;
  height.hi += pad;
  double cell_m = kGridCell_m;
  if ((grid.hi - grid.lo) / cell_m >= static_cast<double>(kMaxGridCells))
    cell_m = (grid.hi - grid.lo) / static_cast<double>(kMaxGridCells) * (1.0 + 1e-9);
  const std::size_t cells = std::min(
      kMaxGridCells, static_cast<std::size_t>(std::floor((grid.hi - grid.lo) / cell_m)) + 1);
  const auto cell_of = [&](double t) -> std::size_t {
    const double k = std::floor((t - grid.lo) / cell_m);
    return k <= 0.0 ? 0 : std::min(cells - 1, static_cast<std::size_t>(k));
  };
  struct CellBounds {
    float across_lo = std::numeric_limits<float>::infinity();
    float across_hi = -std::numeric_limits<float>::infinity();
    float up_lo = std::numeric_limits<float>::infinity();
    float up_hi = -std::numeric_limits<float>::infinity();
    std::size_t first = 0, last = 0;  // range in `used` (segments are in path order)
    bool any = false;
  };
  std::vector<CellBounds> bounds(cells);
  for (std::size_t u = 0; u < used.size(); ++u) {
    for (std::size_t c = cell_of(along_extent[u].lo - pad); c <= cell_of(along_extent[u].hi + pad); ++c) {
      CellBounds& b = bounds[c];
      b.across_lo = std::min(b.across_lo, static_cast<float>(across_extent[u].lo - pad));
      b.across_hi = std::max(b.across_hi, static_cast<float>(across_extent[u].hi + pad));
      b.up_lo = std::min(b.up_lo, static_cast<float>(up_extent[u].lo - pad));
      b.up_hi = std::max(b.up_hi, static_cast<float>(up_extent[u].hi + pad));
      if (!b.any) b.first = u;
      b.last = u;
      b.any = true;
    }
  }

  // Float copies of the segment frames for a first, padded narrow phase.
  struct SegmentF {
    Eigen::Vector3f along, lateral, up;
    float along0, lateral0, up0, length;
  };
  std::vector<SegmentF> seg_f(used.size());
  for (std::size_t u = 0; u < used.size(); ++u) {
    const SegmentBox& box = frame.segments[used[u]];
    const Eigen::Vector3d& p0 = frame.points[used[u]];
    seg_f[u] = {box.rotation.col(0).cast<float>(), box.rotation.col(1).cast<float>(),
                box.rotation.col(2).cast<float>(), static_cast<float>(box.rotation.col(0).dot(p0)),
                static_cast<float>(box.rotation.col(1).dot(p0)),
                static_cast<float>(box.rotation.col(2).dot(p0)), static_cast<float>(box.length_m)};
  }
  // The floor's slope at the window's edge scales the float test's height padding.
  const double edge = std::min(std::max(std::abs(a + lateral_min_m), std::abs(a + lateral_max_m)),
                               0.999 * section.radius_m);
  const double slope = edge / std::sqrt(section.radius_m * section.radius_m - edge * edge);
  const auto pad_f = static_cast<float>(pad);
  const auto pad_h = static_cast<float>(pad * (2.0 + slope));
  const auto lat_lo_f = static_cast<float>(lateral_min_m) - pad_f;
  const auto lat_hi_f = static_cast<float>(lateral_max_m) + pad_f;
  const auto h_lo_f = static_cast<float>(params.min_height_m) - pad_h;
  const auto h_hi_f = static_cast<float>(params.max_height_m) + pad_h;
  const auto a_f = static_cast<float>(a);
  const auto r2_f = static_cast<float>(section.radius_m * section.radius_m);
  const auto d_f = static_cast<float>(section.floor_depth_m);
  const auto rise_a_f = static_cast<float>(section.floor_rise_m(a));
  const auto max_over_f = static_cast<float>(kMaxOvershoot_m) + pad_f;

  const double min_range_sq = params.min_point_range_m * params.min_point_range_m;
  const Eigen::Vector3f up_f = up.cast<float>();
  const Eigen::Vector3f along_f = frame.along.cast<float>();
  const Eigen::Vector3f across_f = across.cast<float>();
  const auto up_lo_f = static_cast<float>(height.lo), up_hi_f = static_cast<float>(height.hi);
  const auto grid_lo_f = static_cast<float>(grid.lo), grid_hi_f = static_cast<float>(grid.hi);
  cloud.for_each([&](const Eigen::Vector3f& point, std::size_t index) {
    const float h = point.dot(up_f);  // height first: the floor under the path fails here
    if (!(h >= up_lo_f && h <= up_hi_f)) return;
    const float t = point.dot(along_f);
    if (!(t >= grid_lo_f && t <= grid_hi_f)) return;
    const CellBounds& b = bounds[cell_of(static_cast<double>(t))];
    if (!b.any || !(h >= b.up_lo && h <= b.up_hi)) return;
    const float w = point.dot(across_f);
    if (!(w >= b.across_lo && w <= b.across_hi)) return;
    // Float narrow phase, padded: the foot's segment, the lateral window, the height
    // above the local floor (this rejects the floor rising beside the path).
    float over_f = std::numeric_limits<float>::infinity();
    std::size_t u_f = b.first;
    for (std::size_t u = b.first; u <= b.last; ++u) {
      const float x = seg_f[u].along.dot(point) - seg_f[u].along0;
      const float o = std::max(0.0f, std::max(-x, x - seg_f[u].length));
      if (o < over_f) {
        over_f = o;
        u_f = u;
      }
      if (o == 0.0f) break;
    }
    if (!(over_f <= max_over_f)) return;
    const SegmentF& sf = seg_f[u_f];
    const float y_f = sf.lateral.dot(point) - sf.lateral0;
    if (!(y_f >= lat_lo_f && y_f <= lat_hi_f)) return;
    const float from_axis = a_f + y_f;
    const float rise_f =
        std::max(0.0f, d_f - std::sqrt(std::max(0.0f, r2_f - from_axis * from_axis))) - rise_a_f;
    const float above_f = sf.up.dot(point) - sf.up0 - rise_f;
    if (!(above_f >= h_lo_f && above_f <= h_hi_f)) return;
    const Eigen::Vector3d p = point.cast<double>();
    const double range_sq = p.squaredNorm();
    if (!(range_sq >= min_range_sq && std::isfinite(range_sq))) return;
    // Exact: the segment the point projects onto (or overshoots least).
    double best_overshoot = kInf;
    Eigen::Vector3d best_local = Eigen::Vector3d::Zero();
    std::size_t best_segment = 0;
    for (std::size_t u = b.first; u <= b.last; ++u) {
      const std::size_t i = used[u];
      const SegmentBox& box = frame.segments[i];
      ++tests;
      const Eigen::Vector3d local = box.rotation.transpose() * (p - frame.points[i]);
      const double overshoot = std::max({0.0, -local.x(), local.x() - box.length_m});
      if (overshoot < best_overshoot) {
        best_overshoot = overshoot;
        best_local = local;
        best_segment = i;
      }
      if (overshoot == 0.0) break;
    }
    if (!(best_overshoot <= kMaxOvershoot_m)) return;
    const double lateral = best_local.y();
    if (!(lateral >= lateral_min_m && lateral <= lateral_max_m)) return;
    const double s = frame.arc_m[best_segment] + best_local.x();
    if (!(s >= arc_min_m && s <= arc_max_m)) return;
    const double above = best_local.z() - section.rise_from_path_m(lateral);
    if (!(above >= params.min_height_m && above <= params.max_height_m)) return;
    out.push_back({index, s, lateral, above});
  });
  std::sort(out.begin(), out.end(), [](const LateralObstaclePoint& l, const LateralObstaclePoint& r) {
    return l.arc_length_m < r.arc_length_m ||
           (l.arc_length_m == r.arc_length_m && l.cloud_index < r.cloud_index);
  });
  if (exact_tests != nullptr) *exact_tests = tests;
  return out;
}

}  // namespace flisp::ugv

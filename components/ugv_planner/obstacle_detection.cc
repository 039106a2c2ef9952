#include "components/ugv_planner/obstacle_detection.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

// The broad phase runs in float; boxes are entered into it with a margin of
// kPaddingAbsolute_m + kPaddingRelative * (the farthest box corner's distance from the
// origin) on every side, well above float rounding (~2e-7 relative in a 3-term dot
// product), so a point that box_contains() accepts is never lost to the broad phase.
constexpr double kPaddingAbsolute_m = 1e-3;
constexpr double kPaddingRelative = 1e-6;
// Shorter segments have no box.
constexpr double kMinSegmentLength_m = 1e-9;

// Extent of a box along unit axis a: [lo, hi] of its points' a-coordinates.
struct Extent {
  double lo;
  double hi;
};

Extent box_extent(const SegmentBox& box, const ObstacleDetectionParams& params,
                  const Eigen::Vector3d& a, double padding_m) {
  const double mid_height =
      0.5 * (params.min_height_above_path_m + params.max_height_above_path_m);
  const double half_height =
      0.5 * (params.max_height_above_path_m - params.min_height_above_path_m);
  const Eigen::Vector3d middle = box.centre + box.rotation.col(2) * mid_height;
  const double half = 0.5 * box.length_m * std::abs(box.rotation.col(0).dot(a)) +
                      params.lateral_half_width_m * std::abs(box.rotation.col(1).dot(a)) +
                      half_height * std::abs(box.rotation.col(2).dot(a));
  const double m = middle.dot(a);
  return {m - half - padding_m, m + half + padding_m};
}

}  // namespace

std::string ObstacleDetectionParams::validate() const {
  ParamCheck check("obstacles");
  check.range("lateral_half_width_m", lateral_half_width_m, 0.0, 100.0, "m", ParamCheck::open_low);
  check.range("min_height_above_path_m", min_height_above_path_m, -100.0, 100.0, "m");
  check.interval(
      max_height_above_path_m > min_height_above_path_m && max_height_above_path_m <= 100.0,
      "max_height_above_path_m", max_height_above_path_m,
      "(min_height_above_path_m = " + ParamCheck::number(min_height_above_path_m) + ", 100]", "m");
  check.range("checked_fraction", checked_fraction, 0.0, 1.0, "", ParamCheck::open_low);
  check.range("grid_cell_length_m", grid_cell_length_m, 0.01, 1000.0, "m");
  check.count("max_grid_cells", max_grid_cells, 1, 100000000);
  check.range("min_point_range_m", min_point_range_m, 0.0, 10.0, "m");
  check.require(min_points_to_block >= 1, "obstacles.min_points_to_block = 0 is outside [1, inf)");
  return check.message();
}

SegmentBox segment_box(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& up) {
  SegmentBox box;
  const Eigen::Vector3d delta = p1 - p0;
  box.length_m = delta.norm();
  box.centre = 0.5 * (p0 + p1);  // Eq. (15): c_i
  if (!(box.length_m >= kMinSegmentLength_m)) return box;
  const Eigen::Vector3d u = delta / box.length_m;
  const Eigen::Vector3d lateral = up.cross(u);
  const double lateral_norm = lateral.norm();
  if (!(lateral_norm > 1e-9 * up.norm())) return box;  // segment parallel to up
  const Eigen::Vector3d v = lateral / lateral_norm;
  box.rotation.col(0) = u;  // Eq. (15): R_i, the segment's frame
  box.rotation.col(1) = v;
  box.rotation.col(2) = u.cross(v);
  box.valid = true;
  return box;
}

bool box_contains(const SegmentBox& box, const ObstacleDetectionParams& params,
                  const Eigen::Vector3d& p, Eigen::Vector3d* local) {
  if (!box.valid) return false;
  const Eigen::Vector3d q = box.rotation.transpose() * (p - box.centre);  // Eq. (15)
  if (local != nullptr) *local = q;
  // Eq. (16): D_i = [-L_i/2, L_i/2] x [-r, r] x [z_min, z_max].
  return std::abs(q.x()) <= 0.5 * box.length_m && std::abs(q.y()) <= params.lateral_half_width_m &&
         q.z() >= params.min_height_above_path_m && q.z() <= params.max_height_above_path_m;
}

ObstacleDetection detect_obstacles(const CloudView& cloud, const std::vector<Eigen::Vector3d>& path,
                                   const ObstacleDetectionParams& params,
                                   const Eigen::Vector3d& up) {
  const std::string problem = params.validate();
  if (!problem.empty()) throw std::invalid_argument("detect_obstacles: " + problem);
  const double up_norm = up.norm();
  if (!(std::isfinite(up_norm) && up_norm > 0.0)) {
    std::ostringstream out;
    out << "detect_obstacles: up = (" << up.transpose() << ") must be finite and non-zero";
    throw std::invalid_argument(out.str());
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k].allFinite()) {
      std::ostringstream out;
      out << "detect_obstacles: path[" << k << "] = (" << path[k].transpose()
          << ") is not finite; the path must be finite everywhere";
      throw std::invalid_argument(out.str());
    }
  }
  if (!cloud.empty()) {
    const std::string layout = cloud.check();
    if (!layout.empty()) throw std::invalid_argument("detect_obstacles: cloud: " + layout);
  }

  ObstacleDetection result;
  const std::size_t n = path.size();
  result.checked_path_points =
      std::min(n, static_cast<std::size_t>(
                      std::floor(params.checked_fraction * static_cast<double>(n) + 1e-9)));
  const std::size_t segments = result.checked_path_points >= 2 ? result.checked_path_points - 1 : 0;
  result.segment_hits.resize(segments);

  // Eq. (15): the boxes, and the arc length at the start of each segment.
  const Eigen::Vector3d up_unit = up / up_norm;
  std::vector<SegmentBox> boxes(segments);
  std::vector<double> arc_start_m(segments, 0.0);
  std::vector<std::size_t> valid_boxes;
  for (std::size_t i = 0; i < segments; ++i) {
    boxes[i] = segment_box(path[i], path[i + 1], up_unit);
    if (i > 0) arc_start_m[i] = arc_start_m[i - 1] + boxes[i - 1].length_m;
    if (boxes[i].valid)
      valid_boxes.push_back(i);
    else
      ++result.degenerate_segments;
  }
  if (valid_boxes.empty() || cloud.empty()) return result;

  // The grid's axes: along (the path's overall horizontal direction), across, up.
  const auto horizontal = [&](const Eigen::Vector3d& a) -> Eigen::Vector3d {
    return a - up_unit * up_unit.dot(a);
  };
  Eigen::Vector3d along = horizontal(path[segments] - path[0]);
  if (along.norm() < 1e-6) along = horizontal(Eigen::Vector3d::UnitX());
  if (along.norm() < 1e-6) along = horizontal(Eigen::Vector3d::UnitY());
  along.normalize();
  const Eigen::Vector3d across = up_unit.cross(along);

  // Broad phase: the 1D grid along `along`, each cell listing its boxes (ascending) and
  // the bounds of those boxes across and up.
  double farthest_m = 0.0;
  for (const std::size_t i : valid_boxes) {
    const double reach = 0.5 * boxes[i].length_m + params.lateral_half_width_m +
                         std::max(std::abs(params.min_height_above_path_m),
                                  std::abs(params.max_height_above_path_m));
    farthest_m = std::max(farthest_m, boxes[i].centre.norm() + reach);
  }
  const double padding_m = kPaddingAbsolute_m + kPaddingRelative * farthest_m;
  std::vector<Extent> along_extent(segments), across_extent(segments), up_extent(segments);
  double up_lo = std::numeric_limits<double>::infinity();
  double up_hi = -std::numeric_limits<double>::infinity();
  double grid_lo = std::numeric_limits<double>::infinity();
  double grid_hi = -std::numeric_limits<double>::infinity();
  for (const std::size_t i : valid_boxes) {
    along_extent[i] = box_extent(boxes[i], params, along, padding_m);
    across_extent[i] = box_extent(boxes[i], params, across, padding_m);
    up_extent[i] = box_extent(boxes[i], params, up_unit, padding_m);
    up_lo = std::min(up_lo, up_extent[i].lo);
    up_hi = std::max(up_hi, up_extent[i].hi);
    grid_lo = std::min(grid_lo, along_extent[i].lo);
    grid_hi = std::max(grid_hi, along_extent[i].hi);
  }
  double cell_m = params.grid_cell_length_m;
  if ((grid_hi - grid_lo) / cell_m >= static_cast<double>(params.max_grid_cells))
    cell_m = (grid_hi - grid_lo) / static_cast<double>(params.max_grid_cells) * (1.0 + 1e-9);
  const double inverse_cell = 1.0 / cell_m;
  const std::size_t cells =
      std::min(params.max_grid_cells,
               static_cast<std::size_t>(std::floor((grid_hi - grid_lo) * inverse_cell)) + 1);
  const auto cell_of = [&](double t) -> std::size_t {  // clamped: t may round past the ends
    const double k = std::floor((t - grid_lo) * inverse_cell);
    return k <= 0.0 ? 0 : std::min(cells - 1, static_cast<std::size_t>(k));
  };
  struct CellBounds {
    float across_lo = std::numeric_limits<float>::infinity();
    float across_hi = -std::numeric_limits<float>::infinity();
    float up_lo = std::numeric_limits<float>::infinity();
    float up_hi = -std::numeric_limits<float>::infinity();
  };
  // Bounds are rounded to float outwards by at most 6e-8 relative, inside the padding.
  std::vector<CellBounds> bounds(cells);
  std::vector<std::size_t> cell_start(cells + 1, 0);
  for (const std::size_t i : valid_boxes) {
    for (std::size_t c = cell_of(along_extent[i].lo); c <= cell_of(along_extent[i].hi); ++c) {
      ++cell_start[c + 1];
      CellBounds& b = bounds[c];
      b.across_lo = std::min(b.across_lo, static_cast<float>(across_extent[i].lo));
      b.across_hi = std::max(b.across_hi, static_cast<float>(across_extent[i].hi));
      b.up_lo = std::min(b.up_lo, static_cast<float>(up_extent[i].lo));
      b.up_hi = std::max(b.up_hi, static_cast<float>(up_extent[i].hi));
    }
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::size_t> cell_boxes(cell_start[cells]);
  {
    std::vector<std::size_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (const std::size_t i : valid_boxes)
      for (std::size_t c = cell_of(along_extent[i].lo); c <= cell_of(along_extent[i].hi); ++c)
        cell_boxes[fill[c]++] = i;
  }

  const double min_range_sq = params.min_point_range_m * params.min_point_range_m;
  const Eigen::Vector3f up_f = up_unit.cast<float>();
  const Eigen::Vector3f along_f = along.cast<float>();
  const Eigen::Vector3f across_f = across.cast<float>();
  const float up_lo_f = static_cast<float>(up_lo);
  const float up_hi_f = static_cast<float>(up_hi);
  const float grid_lo_f = static_cast<float>(grid_lo);
  const float grid_hi_f = static_cast<float>(grid_hi);
  cloud.for_each([&](const Eigen::Vector3f& point, std::size_t index) {
    // Broad phase, in float. A NaN or infinite coordinate makes one of the three
    // projections (an orthonormal basis) NaN or infinite, which fails its range test.
    const float h = point.dot(up_f);  // height first: rejects floor and ceiling
    if (!(h >= up_lo_f && h <= up_hi_f)) return;
    const float t = point.dot(along_f);  // one projection onto the grid: O(1) cell index
    if (!(t >= grid_lo_f && t <= grid_hi_f)) return;
    const std::size_t c = cell_of(static_cast<double>(t));
    const CellBounds& b = bounds[c];
    if (!(h >= b.up_lo && h <= b.up_hi)) return;
    const float a = point.dot(across_f);
    if (!(a >= b.across_lo && a <= b.across_hi)) return;
    // Narrow phase, in double: eq. (15)-(16) against each box of the cell.
    const Eigen::Vector3d p = point.cast<double>();
    const double range_sq = p.squaredNorm();
    if (!(range_sq >= min_range_sq && std::isfinite(range_sq))) return;
    std::size_t obstacle = ObstacleDetection::kNone;
    for (std::size_t k = cell_start[c]; k < cell_start[c + 1]; ++k) {
      const std::size_t i = cell_boxes[k];
      ++result.box_tests;
      Eigen::Vector3d local;
      if (!box_contains(boxes[i], params, p, &local)) continue;  // narrow phase
      if (obstacle == ObstacleDetection::kNone) {
        obstacle = result.points.size();
        ObstaclePoint o;
        o.cloud_index = index;
        o.point = point;
        o.segment = i;
        o.arc_length_m = arc_start_m[i] + 0.5 * boxes[i].length_m + local.x();
        o.lateral_offset_m = local.y();
        o.height_above_path_m = local.z();
        result.points.push_back(o);
      }
      result.segment_hits[i].push_back(obstacle);
    }
  });

  for (std::size_t i = 0; i < segments; ++i) {
    if (result.segment_hits[i].size() >= params.min_points_to_block) {
      result.first_blocked_segment = i;
      break;
    }
  }
  return result;
}

}  // namespace flisp::ugv

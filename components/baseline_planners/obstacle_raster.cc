#include "components/baseline_planners/obstacle_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flisp::baseline {

namespace {

constexpr float kUnknown = std::numeric_limits<float>::infinity();

// Running minimum over +-radius cells along rows, then along columns: the
// square-window minimum of `values` (in place).
void square_window_min(std::vector<float>& values, int cols, int rows, int radius) {
  std::vector<float> line;
  auto pass = [&](int lines, int length, auto at) {
    line.resize(static_cast<std::size_t>(length));
    for (int l = 0; l < lines; ++l) {
      for (int i = 0; i < length; ++i) line[static_cast<std::size_t>(i)] = at(l, i);
      for (int i = 0; i < length; ++i) {
        float lowest = kUnknown;
        const int from = std::max(0, i - radius);
        const int to = std::min(length - 1, i + radius);
        for (int j = from; j <= to; ++j)
          lowest = std::min(lowest, line[static_cast<std::size_t>(j)]);
        at(l, i) = lowest;
      }
    }
  };
  auto element = [&values, cols](int row, int col) -> float& {
    return values[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                  static_cast<std::size_t>(col)];
  };
  pass(rows, cols, [&](int row, int col) -> float& { return element(row, col); });
  pass(cols, rows, [&](int col, int row) -> float& { return element(row, col); });
}

// Azimuth bins over (-pi, pi] of the level frame.
struct Visibility {
  explicit Visibility(double bin_rad)
      : bins(static_cast<std::size_t>(std::ceil(2.0 * M_PI / bin_rad))),
        per_rad(static_cast<double>(bins) / (2.0 * M_PI)) {}
  std::size_t bin_of(double x, double y) const {
    const auto bin = static_cast<std::size_t>((std::atan2(y, x) + M_PI) * per_rad);
    return std::min(bin, bins - 1);
  }
  std::size_t bins;
  double per_rad;
};

}  // namespace

float FloorGrid::at(double x_m, double y_m) const {
  const Cell cell = geometry.cell_of(x_m, y_m);
  return geometry.contains(cell) ? local_floor_z_m[geometry.index(cell)] : kUnknown;
}

std::string rasterize_obstacles(const ugv::CloudView& cloud,
                                const Eigen::Matrix3f& level_from_lidar, const GridGeometry& grid,
                                const LocalMapParams& params, const ugv::InputCheckParams& input,
                                ObstacleRaster& raster) {
  raster = ObstacleRaster{};
  // The floor grid reaches floor_window_m beyond the map's grid on every side, so
  // that cells at the map's edge see their whole window.
  const double margin = params.floor_window_m;
  const double x_lo = grid.origin_x_m - margin;
  const double y_lo = grid.origin_y_m - margin;
  const double x_hi = grid.origin_x_m + grid.cols * grid.resolution_m + margin;
  const double y_hi = grid.origin_y_m + grid.rows * grid.resolution_m + margin;
  const float min_range2 = static_cast<float>(input.min_point_range_m * input.min_point_range_m);
  const float max_range2 = static_cast<float>(input.max_point_range_m * input.max_point_range_m);

  std::vector<Eigen::Vector3f> window;
  std::vector<float> vehicle_floor;
  const Visibility visibility(params.visibility_bin_rad);
  std::vector<float> seen_range(visibility.bins, 0.0f);
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) {
    const float range2 = p.squaredNorm();
    if (!(range2 >= min_range2 && range2 <= max_range2)) return;  // NaN and inf fail too
    const Eigen::Vector3f q = level_from_lidar * p;
    if (q.z() < 0.0f) {  // a downward beam: it passed over the floor on its way
      float& seen = seen_range[visibility.bin_of(q.x(), q.y())];
      seen = std::max(seen, std::hypot(q.x(), q.y()));
    }
    if (q.x() >= 0.0f && q.x() <= params.vehicle_floor_length_m &&
        std::abs(q.y()) <= params.vehicle_floor_half_width_m) {
      vehicle_floor.push_back(q.z());
    }
    if (q.x() < x_lo || q.x() >= x_hi || q.y() < y_lo || q.y() >= y_hi) return;
    window.push_back(q);
  });
  if (vehicle_floor.size() < params.vehicle_floor_min_points) {
    std::ostringstream reason;
    reason << "no floor seen ahead of the vehicle: " << vehicle_floor.size() << " points within "
           << params.vehicle_floor_half_width_m << " m of its heading and "
           << params.vehicle_floor_length_m << " m ahead (at least "
           << params.vehicle_floor_min_points << " needed)";
    return reason.str();
  }
  const auto tenth = vehicle_floor.begin() + static_cast<std::ptrdiff_t>(vehicle_floor.size() / 10);
  std::nth_element(vehicle_floor.begin(), tenth, vehicle_floor.end());
  raster.vehicle_floor_z_m = *tenth;

  // The lowest point per floor cell, then its square-window minimum: the local floor.
  FloorGrid& floor = raster.floor;
  floor.geometry = GridGeometry::covering(x_lo, x_hi, y_lo, y_hi, params.floor_cell_m);
  floor.local_floor_z_m.assign(floor.geometry.size(), kUnknown);
  for (const Eigen::Vector3f& q : window) {
    const Cell cell = floor.geometry.cell_of(q.x(), q.y());
    if (!floor.geometry.contains(cell)) continue;
    float& lowest = floor.local_floor_z_m[floor.geometry.index(cell)];
    lowest = std::min(lowest, q.z());
  }
  square_window_min(floor.local_floor_z_m, floor.geometry.cols, floor.geometry.rows,
                    static_cast<int>(std::ceil(params.floor_window_m / params.floor_cell_m)));

  // The bottom of each cross-section strip: its lowest return.
  const auto strip_of = [&](float x) {
    return static_cast<std::size_t>((x - x_lo) / params.cross_section_strip_m);
  };
  std::vector<float> strip_bottom(strip_of(static_cast<float>(x_hi)) + 1, kUnknown);
  for (const Eigen::Vector3f& q : window) {
    float& bottom = strip_bottom[strip_of(q.x())];
    bottom = std::min(bottom, q.z());
  }

  // Unseen cells, then obstacle points: in the vehicle's height band above their
  // local floor, or above a floor risen too far up the side of the invert.
  raster.occupied.assign(grid.size(), kFree);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d centre = grid.centre(grid.cell_at(i));
    if (centre.norm() <= seen_range[visibility.bin_of(centre.x(), centre.y())]) continue;
    raster.occupied[i] = kUnseen;
    ++raster.unseen_cells;
  }
  const float min_height = static_cast<float>(params.min_obstacle_height_m);
  const float max_height = static_cast<float>(params.max_obstacle_height_m);
  const float max_rise = static_cast<float>(params.max_floor_rise_m);
  for (const Eigen::Vector3f& q : window) {
    const Cell cell = grid.cell_of(q.x(), q.y());
    if (!grid.contains(cell)) continue;
    ++raster.points_in_window;
    const float height = q.z() - floor.at(q.x(), q.y());
    const float rise = q.z() - strip_bottom[strip_of(q.x())];
    const bool stands_in_the_way = height >= min_height && height <= max_height;
    const bool too_far_up_the_side = rise >= max_rise && rise <= max_rise + max_height;
    if (!stands_in_the_way && !too_far_up_the_side) continue;
    ++raster.obstacle_points;
    std::uint8_t& state = raster.occupied[grid.index(cell)];
    if (state == kObstacle) continue;
    raster.unseen_cells -= state == kUnseen ? 1 : 0;
    ++raster.obstacle_cells;
    state = kObstacle;
  }
  return "";
}

}  // namespace flisp::baseline

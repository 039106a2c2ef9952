// The 2D grid both baselines plan on: a rectangle of square cells in the level
// frame of one LiDAR frame (x forward, y left, z up against gravity), cell
// (col, row) covering x in [origin_x + col * res, origin_x + (col + 1) * res),
// likewise y by row. Row-major storage: index = row * cols + col.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

namespace flisp::baseline {

struct Cell {
  int col = 0;
  int row = 0;
  bool operator==(const Cell& other) const { return col == other.col && row == other.row; }
};

struct GridGeometry {
  double origin_x_m = 0.0;  ///< x of the cells' lower edge in column 0
  double origin_y_m = 0.0;  ///< y of the cells' lower edge in row 0
  double resolution_m = 0.1;
  int cols = 0;  ///< along x
  int rows = 0;  ///< along y

  /// The grid covering x in [x_min, x_max] and y in [y_min, y_max] with cells of `resolution_m`.
  static GridGeometry covering(double x_min, double x_max, double y_min, double y_max,
                               double resolution_m) {
    GridGeometry g;
    g.origin_x_m = x_min;
    g.origin_y_m = y_min;
    g.resolution_m = resolution_m;
    g.cols = static_cast<int>(std::ceil((x_max - x_min) / resolution_m));
    g.rows = static_cast<int>(std::ceil((y_max - y_min) / resolution_m));
    return g;
  }

  std::size_t size() const {
    return static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  }
  bool contains(const Cell& c) const {
    return c.col >= 0 && c.row >= 0 && c.col < cols && c.row < rows;
  }
  std::size_t index(const Cell& c) const {
    return static_cast<std::size_t>(c.row) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(c.col);
  }
  Cell cell_at(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(cols)),
            static_cast<int>(index / static_cast<std::size_t>(cols))};
  }
  /// The cell holding (x, y); it may lie outside the grid (check contains()).
  Cell cell_of(double x_m, double y_m) const {
    return {static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)),
            static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m))};
  }
  Eigen::Vector2d centre(const Cell& c) const {
    return {origin_x_m + (c.col + 0.5) * resolution_m, origin_y_m + (c.row + 0.5) * resolution_m};
  }
};

}  // namespace flisp::baseline

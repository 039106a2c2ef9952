// Inflation, the second stage of both baselines (paper Fig. 23, "C-Space
// Generation"): every cell's distance to the nearest obstacle cell, and the cells
// closer than the inflation radius (0.7 m, Table III) blocked, so that the
// vehicle can be planned for as a point.
#pragma once

#include <cstdint>
#include <vector>

#include "components/baseline_planners/grid_geometry.h"

namespace flisp::baseline {

struct InflatedGrid {
  /// Euclidean distance from each cell's centre to the nearest obstacle cell's
  /// centre [m]; +inf when the grid holds no obstacle.
  std::vector<float> clearance_m;
  /// 1 where clearance_m <= the inflation radius (obstacle cells included).
  std::vector<std::uint8_t> blocked;
  std::size_t blocked_cells = 0;
};

/// Exact Euclidean distance transform (Felzenszwalb and Huttenlocher's lower
/// envelope of parabolas, by columns then rows; O(cells)) of `occupied`, then the
/// cells within `radius_m` blocked.
InflatedGrid inflate_obstacles(const std::vector<std::uint8_t>& occupied, const GridGeometry& grid,
                               double radius_m);

}  // namespace flisp::baseline

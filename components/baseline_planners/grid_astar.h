// Method III's search (paper section VI, "Grid A*"): A* over the 8-connected free
// cells of the inflated grid with the octile distance as heuristic (admissible and
// consistent for moves of 1 and sqrt(2) cells, so the path is a shortest one).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "components/baseline_planners/grid_geometry.h"

namespace flisp::baseline {

struct GridPath {
  bool found = false;
  std::vector<Cell> cells;  ///< start to goal, every cell visited
  double length_m = 0.0;
  std::size_t expanded = 0;  ///< cells taken off the open list
};

/// Octile distance between two cells [m]: the shortest 8-connected path on an
/// empty grid.
double octile_distance_m(const GridGeometry& grid, const Cell& a, const Cell& b);

/// A shortest 8-connected path from `start` to `goal` over cells with blocked == 0
/// (no corner cutting, as goal_selection.h's for_each_free_neighbour). Ties in f
/// go to the larger g (deeper first), which keeps open-corridor searches narrow.
GridPath astar_8_connected(const GridGeometry& grid, const std::vector<std::uint8_t>& blocked,
                           const Cell& start, const Cell& goal);

/// The turning points of a cell path: first and last cell and every cell where the
/// move direction changes (the cells between lie on the segments). The geometry
/// and the smoothness S are those of the full path.
std::vector<Cell> turning_cells(const std::vector<Cell>& cells);

}  // namespace flisp::baseline

#include "components/baseline_planners/grid_astar.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>

#include "components/baseline_planners/goal_selection.h"

namespace flisp::baseline {

double octile_distance_m(const GridGeometry& grid, const Cell& a, const Cell& b) {
  const int dx = std::abs(a.col - b.col);
  const int dy = std::abs(a.row - b.row);
  return grid.resolution_m * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
}

GridPath astar_8_connected(const GridGeometry& grid, const std::vector<std::uint8_t>& blocked,
                           const Cell& start, const Cell& goal) {
  GridPath result;
  auto free = [&](const Cell& c) { return grid.contains(c) && blocked[grid.index(c)] == 0; };
  if (!free(start) || !free(goal)) return result;

  struct Open {
    double f;
    double g;
    std::size_t index;
    bool operator<(const Open& other) const {  // priority_queue: top is the largest
      return f != other.f ? f > other.f : g < other.g;
    }
  };
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> g(grid.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(grid.size(), kNone);
  std::vector<std::uint8_t> closed(grid.size(), 0);
  std::priority_queue<Open> open;
  const std::size_t start_index = grid.index(start);
  const std::size_t goal_index = grid.index(goal);
  g[start_index] = 0.0;
  open.push({octile_distance_m(grid, start, goal), 0.0, start_index});

  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.index] != 0) continue;  // a stale entry
    closed[top.index] = 1;
    ++result.expanded;
    if (top.index == goal_index) break;
    const Cell cell = grid.cell_at(top.index);
    for_each_free_neighbour(grid, blocked, cell, [&](const Cell& next, double step_cells) {
      const std::size_t index = grid.index(next);
      if (closed[index] != 0) return;
      const double candidate = top.g + step_cells * grid.resolution_m;
      if (candidate >= g[index]) return;
      g[index] = candidate;
      parent[index] = top.index;
      open.push({candidate + octile_distance_m(grid, next, goal), candidate, index});
    });
  }
  if (closed[goal_index] == 0) return result;

  result.found = true;
  result.length_m = g[goal_index];
  for (std::size_t index = goal_index; index != kNone; index = parent[index]) {
    result.cells.push_back(grid.cell_at(index));
  }
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

std::vector<Cell> turning_cells(const std::vector<Cell>& cells) {
  if (cells.size() <= 2) return cells;
  std::vector<Cell> turns{cells.front()};
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    const int in_x = cells[i].col - cells[i - 1].col;
    const int in_y = cells[i].row - cells[i - 1].row;
    const int out_x = cells[i + 1].col - cells[i].col;
    const int out_y = cells[i + 1].row - cells[i].row;
    if (in_x != out_x || in_y != out_y) turns.push_back(cells[i]);
  }
  turns.push_back(cells.back());
  return turns;
}

}  // namespace flisp::baseline

// The goal both baselines plan to: the free cell reachable from the vehicle at the
// planning horizon (Table III: 30 m for Method III, 25 m for Method II) that lies
// farthest inside the free corridor. A map-based planner of the paper is given its
// goal along the tunnel; here, without a map or a tunnel model, "along the tunnel"
// is where the inflated grid leaves the most room: the most central reachable cell
// on the horizon circle ahead.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/baseline_planners/grid_geometry.h"
#include "components/baseline_planners/inflation.h"

namespace flisp::baseline {

struct GoalChoice {
  bool found = false;
  Cell goal;
  double goal_distance_m = 0.0;   ///< from the start cell's centre
  double goal_clearance_m = 0.0;  ///< to the nearest obstacle cell
  /// The farthest any cell reachable from the start lies from it (within the horizon).
  double farthest_reachable_m = 0.0;
  /// Why there is no goal: "blocked: ..." with the distances involved.
  std::string reason;
};

/// 8-connected moves from `cell` that stay on the grid and off blocked cells; a
/// diagonal move also needs both cells beside it free (no cutting corners).
/// Calls f(neighbour, step_cells) with step_cells 1 or sqrt(2).
template <class F>
void for_each_free_neighbour(const GridGeometry& grid, const std::vector<std::uint8_t>& blocked,
                             const Cell& cell, F&& f) {
  auto is_free = [&](const Cell& c) { return grid.contains(c) && blocked[grid.index(c)] == 0; };
  static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                       {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (const auto& move : kMoves) {
    const Cell next{cell.col + move[0], cell.row + move[1]};
    if (!is_free(next)) continue;
    const bool diagonal = move[0] != 0 && move[1] != 0;
    if (diagonal &&
        (!is_free({cell.col + move[0], cell.row}) || !is_free({cell.col, cell.row + move[1]}))) {
      continue;
    }
    f(next, diagonal ? 1.4142135623730951 : 1.0);
  }
}

/// Floods the free cells reachable from `start` within `horizon_m` of it and picks,
/// among those ahead of it (x above the start's) in the last cell-wide ring at the
/// horizon, the one with the largest clearance (ties: the one nearest straight
/// ahead). `inflation_radius_m` only words the reasons.
GoalChoice choose_goal(const GridGeometry& grid, const InflatedGrid& inflated, const Cell& start,
                       double horizon_m, double inflation_radius_m);

}  // namespace flisp::baseline

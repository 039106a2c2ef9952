#include "components/baseline_planners/goal_selection.h"

#include <cmath>
#include <deque>
#include <sstream>

namespace flisp::baseline {

GoalChoice choose_goal(const GridGeometry& grid, const InflatedGrid& inflated, const Cell& start,
                       double horizon_m, double inflation_radius_m) {
  GoalChoice choice;
  if (!grid.contains(start) || inflated.blocked[grid.index(start)] != 0) {
    std::ostringstream reason;
    reason << "blocked: the vehicle stands within the inflation radius " << inflation_radius_m
           << " m of an obstacle (clearance "
           << (grid.contains(start) ? inflated.clearance_m[grid.index(start)] : 0.0f) << " m)";
    choice.reason = reason.str();
    return choice;
  }
  const Eigen::Vector2d origin = grid.centre(start);
  const double ring_inner_m = horizon_m - grid.resolution_m;
  std::vector<std::uint8_t> reached(grid.size(), 0);
  std::deque<Cell> frontier{start};
  reached[grid.index(start)] = 1;
  double best_clearance = -1.0;
  double best_bearing = 0.0;
  while (!frontier.empty()) {
    const Cell cell = frontier.front();
    frontier.pop_front();
    const Eigen::Vector2d offset = grid.centre(cell) - origin;
    const double distance = offset.norm();
    choice.farthest_reachable_m = std::max(choice.farthest_reachable_m, distance);
    if (distance > ring_inner_m && offset.x() > 0.0) {
      const double clearance = inflated.clearance_m[grid.index(cell)];
      const double bearing = std::abs(std::atan2(offset.y(), offset.x()));
      if (clearance > best_clearance || (clearance == best_clearance && bearing < best_bearing)) {
        best_clearance = clearance;
        best_bearing = bearing;
        choice.found = true;
        choice.goal = cell;
        choice.goal_distance_m = distance;
        choice.goal_clearance_m = clearance;
      }
    }
    for_each_free_neighbour(grid, inflated.blocked, cell, [&](const Cell& next, double) {
      const std::size_t index = grid.index(next);
      if (reached[index] != 0 || (grid.centre(next) - origin).norm() > horizon_m) return;
      reached[index] = 1;
      frontier.push_back(next);
    });
  }
  if (!choice.found) {
    std::ostringstream reason;
    reason << "blocked: no free cell reachable at the " << horizon_m
           << " m horizon; the farthest reachable lies " << choice.farthest_reachable_m
           << " m from the vehicle (obstacles inflated by " << inflation_radius_m << " m)";
    choice.reason = reason.str();
  }
  return choice;
}

}  // namespace flisp::baseline

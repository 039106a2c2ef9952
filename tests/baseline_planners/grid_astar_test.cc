// Method III's search: 8-connected A* with the octile heuristic, against a
// brute-force Dijkstra, and the turning-cell reduction of its paths.
#include "components/baseline_planners/grid_astar.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <random>

#include "components/baseline_planners/goal_selection.h"

namespace flisp::baseline::test {
namespace {

// Shortest 8-connected path length by Dijkstra (the same moves as A*).
double dijkstra_length(const GridGeometry& grid, const std::vector<std::uint8_t>& blocked,
                       const Cell& start, const Cell& goal) {
  std::vector<double> dist(grid.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[grid.index(start)] = 0.0;
  open.push({0.0, grid.index(start)});
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d > dist[index]) continue;
    for_each_free_neighbour(grid, blocked, grid.cell_at(index), [&](const Cell& next, double step) {
      const double candidate = d + step * grid.resolution_m;
      if (candidate < dist[grid.index(next)]) {
        dist[grid.index(next)] = candidate;
        open.push({candidate, grid.index(next)});
      }
    });
  }
  return dist[grid.index(goal)];
}

void check_connected_and_free(const GridGeometry& grid, const std::vector<std::uint8_t>& blocked,
                              const GridPath& path) {
  for (std::size_t i = 0; i < path.cells.size(); ++i) {
    REQUIRE(blocked[grid.index(path.cells[i])] == 0);
    if (i == 0) continue;
    const int dx = std::abs(path.cells[i].col - path.cells[i - 1].col);
    const int dy = std::abs(path.cells[i].row - path.cells[i - 1].row);
    REQUIRE(std::max(dx, dy) == 1);
    if (dx == 1 && dy == 1) {  // no corner cut
      REQUIRE(blocked[grid.index({path.cells[i].col, path.cells[i - 1].row})] == 0);
      REQUIRE(blocked[grid.index({path.cells[i - 1].col, path.cells[i].row})] == 0);
    }
  }
}

TEST_CASE("on an empty grid A* follows the octile distance", "[grid_astar]") {
  const GridGeometry grid = GridGeometry::covering(0.0, 10.0, 0.0, 5.0, 0.1);
  const std::vector<std::uint8_t> blocked(grid.size(), 0);
  const GridPath straight = astar_8_connected(grid, blocked, {0, 20}, {99, 20});
  REQUIRE(straight.found);
  CHECK(straight.length_m == Approx(9.9));
  CHECK(straight.cells.size() == 100);
  CHECK(straight.expanded == 100);  // the heuristic is exact on an empty grid
  CHECK(turning_cells(straight.cells).size() == 2);

  const GridPath slanted = astar_8_connected(grid, blocked, {0, 0}, {60, 20});
  REQUIRE(slanted.found);
  CHECK(slanted.length_m == Approx(octile_distance_m(grid, {0, 0}, {60, 20})));
  CHECK(octile_distance_m(grid, {0, 0}, {60, 20}) == Approx(0.1 * (40 + 20 * std::sqrt(2.0))));
  check_connected_and_free(grid, blocked, slanted);
}

TEST_CASE("A* is optimal and never cuts corners (random grids against Dijkstra)", "[grid_astar]") {
  const GridGeometry grid = GridGeometry::covering(0.0, 6.0, 0.0, 4.0, 0.1);
  std::mt19937 random(3);
  std::bernoulli_distribution obstacle(0.3);
  int found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    INFO("trial " << trial);
    std::vector<std::uint8_t> blocked(grid.size());
    for (auto& b : blocked) b = obstacle(random) ? 1 : 0;
    const Cell start{0, 0};
    const Cell goal{grid.cols - 1, grid.rows - 1};
    blocked[grid.index(start)] = 0;
    blocked[grid.index(goal)] = 0;
    const GridPath path = astar_8_connected(grid, blocked, start, goal);
    const double reference = dijkstra_length(grid, blocked, start, goal);
    REQUIRE(path.found == std::isfinite(reference));
    if (!path.found) continue;
    ++found;
    CHECK(path.length_m == Approx(reference).epsilon(1e-12));
    CHECK(path.cells.front() == start);
    CHECK(path.cells.back() == goal);
    check_connected_and_free(grid, blocked, path);
  }
  CHECK(found > 5);
}

TEST_CASE("a diagonal pair of blocked cells is not squeezed through", "[grid_astar]") {
  const GridGeometry grid = GridGeometry::covering(0.0, 0.3, 0.0, 0.3, 0.1);
  std::vector<std::uint8_t> blocked(grid.size(), 0);
  // Blocked: (1, 0) and (0, 1); the only way from (0, 0) is the corner between them.
  blocked[grid.index({1, 0})] = 1;
  blocked[grid.index({0, 1})] = 1;
  CHECK_FALSE(astar_8_connected(grid, blocked, {0, 0}, {2, 2}).found);
  CHECK_FALSE(astar_8_connected(grid, blocked, {1, 1}, {1, 0}).found);  // goal blocked
}

TEST_CASE("turning cells keep the ends and every change of direction", "[grid_astar]") {
  const std::vector<Cell> path{{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {5, 2}, {6, 2}};
  CHECK(turning_cells(path) == std::vector<Cell>{{0, 0}, {2, 0}, {4, 2}, {6, 2}});
  CHECK(turning_cells({{0, 0}, {1, 1}}) == std::vector<Cell>{{0, 0}, {1, 1}});
  CHECK(turning_cells({}).empty());
}

}  // namespace
}  // namespace flisp::baseline::test

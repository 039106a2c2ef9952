// The local obstacle map both baselines share: rasterization (obstacles on a
// curved floor, unseen cells), inflation (exact distance transform), the goal
// choice, and the map's parameter checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "components/baseline_planners/goal_selection.h"
#include "components/baseline_planners/inflation.h"
#include "components/baseline_planners/local_obstacle_map.h"
#include "tests/baseline_planners/path_checks.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::baseline::test {
namespace {

using ugv::test::make_tunnel_scan;
using ugv::test::TunnelScan;
using ugv::test::TunnelScanSpec;

std::uint8_t state_at(const LocalObstacleMap& map, double x, double y) {
  return map.raster.occupied[map.grid.index(map.grid.cell_of(x, y))];
}
bool blocked_at(const LocalObstacleMap& map, double x, double y) {
  return map.inflated.blocked[map.grid.index(map.grid.cell_of(x, y))] != 0;
}

LocalObstacleMap map_of(const TunnelScan& scan, double horizon_m = 30.0) {
  LocalObstacleMap map;
  ugv::StageTimings timings;
  ugv::PlanStatus failure = ugv::PlanStatus::ok;
  const std::string problem = build_local_map(scan.view(), scan.specific_force_mps2(),
                                              LocalMapParams{}, horizon_m, map, timings, failure);
  INFO(problem);
  REQUIRE(problem.empty());
  CHECK(stage_names(timings) == std::vector<std::string>{"rasterization", "inflation"});
  return map;
}

TEST_CASE(
    "a straight tunnel: the invert free, its rising sides and walls obstacles, outside unseen",
    "[local_map]") {
  const LocalObstacleMap map = map_of(make_tunnel_scan(TunnelScanSpec{}));
  CHECK(map.raster.vehicle_floor_z_m == Approx(-1.2).margin(0.02));
  CHECK(map.grid.resolution_m == 0.1);
  for (double x : {2.0, 5.0, 10.0, 20.0, 29.5}) {
    INFO("x = " << x);
    // The drivable invert: rising less than 0.33 (|y| < ~2 m in a 13 m tunnel).
    for (double y = -1.75; y <= 1.75; y += 0.25) {
      INFO("y = " << y);
      CHECK(state_at(map, x, y) == kFree);
    }
    CHECK_FALSE(blocked_at(map, x, 0.0));
    CHECK_FALSE(blocked_at(map, x, 1.2));
    // Outside the tunnel's 6.5 m radius no beam passed: unseen.
    CHECK(state_at(map, x, 8.0) == kUnseen);
    CHECK(state_at(map, x, -8.0) == kUnseen);
  }
  for (double x : {5.0, 10.0, 20.0}) {
    INFO("x = " << x);
    // The wall between the drivable invert and the tunnel's widest point: obstacle
    // cells where its points fall (a cell between them may hold none), all blocked.
    for (double y : {-4.5, -3.5, -2.9, 2.9, 3.5, 4.5}) {
      INFO("y = " << y);
      CHECK(blocked_at(map, x, y));
    }
    std::size_t wall_obstacles = 0;
    for (double dx = -0.5; dx <= 0.5; dx += 0.1) {
      for (double y = 2.5; y < 4.0; y += 0.1)
        wall_obstacles += state_at(map, x + dx, y) == kObstacle;
    }
    CHECK(wall_obstacles > 0);
  }
  CHECK(map.raster.obstacle_points > 1000);
  CHECK(map.raster.obstacle_cells > 0);
  CHECK(map.raster.unseen_cells > 0);
}

TEST_CASE("a person on the invert is an obstacle, inflated by 0.7 m", "[local_map]") {
  TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0, 0.25, 1.8});
  const LocalObstacleMap map = map_of(make_tunnel_scan(spec));
  CHECK(state_at(map, 9.75, 0.0) == kObstacle);  // its front, facing the LiDAR
  CHECK(blocked_at(map, 9.75 - 0.6, 0.0));
  CHECK_FALSE(blocked_at(map, 9.75 - 0.9, 0.0));
  CHECK(state_at(map, 8.0, 0.0) == kFree);
  // Behind it no downward beam reached the floor: unseen, and so blocked.
  CHECK(state_at(map, 12.0, 0.0) == kUnseen);
  CHECK(blocked_at(map, 12.0, 0.0));
  // Beside it the invert is free.
  CHECK_FALSE(blocked_at(map, 10.0, 1.3));
  CHECK_FALSE(blocked_at(map, 10.0, -1.3));
}

TEST_CASE("in a bend the wall hiding the tunnel beyond leaves that part unseen, not free",
          "[local_map]") {
  TunnelScanSpec spec;
  spec.curve_radius_m = 100.0;
  spec.curve_start_x_m = 5.0;
  const TunnelScan scan = make_tunnel_scan(spec);
  const LocalObstacleMap map = map_of(scan);
  // The inner wall's lower part beyond its tangent point hides behind the wall
  // itself; the part above it is seen, but no downward beam reaches its floor.
  for (double x : {27.0, 29.0, 30.5}) {
    INFO("x = " << x);
    CHECK(blocked_at(map, x, 7.0));
  }
  // No cell reachable from the vehicle lies on the wall. Up to 2.9 m from the axis
  // it can (22-30 m ahead, where the invert has risen 0.7 m): that strip of the
  // inner side is hidden behind the nearer inner wall, yet beams pass over it to
  // the floor beyond, so it is seen and holds no return, as the single-frame
  // planners' "cost-free void" of the paper's appendix B (docs/baselines.md).
  std::vector<std::uint8_t> reached(map.grid.size(), 0);
  std::vector<Cell> frontier{map.start};
  reached[map.grid.index(map.start)] = 1;
  double worst = 0.0;
  while (!frontier.empty()) {
    const Cell cell = frontier.back();
    frontier.pop_back();
    const Eigen::Vector2d c = map.grid.centre(cell);
    const Eigen::Vector3d world = scan.world_from_lidar * Eigen::Vector3d(c.x(), c.y(), -1.2);
    worst = std::max(worst, std::abs(ugv::test::lateral_offset_from_axis_m(spec, world)));
    for_each_free_neighbour(map.grid, map.inflated.blocked, cell, [&](const Cell& next, double) {
      if (reached[map.grid.index(next)] != 0) return;
      reached[map.grid.index(next)] = 1;
      frontier.push_back(next);
    });
  }
  CHECK(worst < 3.0);
}

TEST_CASE("inflation is the exact Euclidean distance transform", "[local_map]") {
  GridGeometry grid = GridGeometry::covering(-1.0, 5.0, -2.0, 2.0, 0.1);
  std::mt19937 random(7);
  std::bernoulli_distribution obstacle(0.01);
  std::vector<std::uint8_t> occupied(grid.size(), 0);
  std::vector<Cell> obstacles;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!obstacle(random)) continue;
    occupied[i] = kObstacle;
    obstacles.push_back(grid.cell_at(i));
  }
  REQUIRE(obstacles.size() > 10);
  const InflatedGrid inflated = inflate_obstacles(occupied, grid, 0.35);
  std::size_t blocked = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Eigen::Vector2d c = grid.centre(grid.cell_at(i));
    double nearest = std::numeric_limits<double>::infinity();
    for (const Cell& o : obstacles) nearest = std::min(nearest, (grid.centre(o) - c).norm());
    REQUIRE(inflated.clearance_m[i] == Approx(nearest).margin(1e-5));
    CHECK((inflated.blocked[i] != 0) == (nearest <= 0.35 + 1e-6));
    blocked += inflated.blocked[i];
  }
  CHECK(inflated.blocked_cells == blocked);

  const InflatedGrid empty =
      inflate_obstacles(std::vector<std::uint8_t>(grid.size(), 0), grid, 0.7);
  CHECK(std::isinf(empty.clearance_m[0]));
  CHECK(empty.blocked_cells == 0);
}

// A 40 x 10 m grid with walls at |y| >= 2 m, inflated by 0.5 m.
struct Corridor {
  GridGeometry grid = GridGeometry::covering(-2.0, 38.0, -5.0, 5.0, 0.1);
  std::vector<std::uint8_t> occupied = std::vector<std::uint8_t>(grid.size(), 0);

  Corridor() {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      if (std::abs(grid.centre(grid.cell_at(i)).y()) >= 2.0) occupied[i] = kObstacle;
    }
  }
  void wall_across(double x) {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      if (std::abs(grid.centre(grid.cell_at(i)).x() - x) < 0.1) occupied[i] = kObstacle;
    }
  }
  GoalChoice goal(double horizon_m) const {
    return choose_goal(grid, inflate_obstacles(occupied, grid, 0.5), grid.cell_of(0.0, 0.0),
                       horizon_m, 0.5);
  }
};

TEST_CASE("the goal: the most central reachable cell at the horizon ahead", "[local_map]") {
  const Corridor corridor;
  const GoalChoice goal = corridor.goal(15.0);
  REQUIRE(goal.found);
  const Eigen::Vector2d at = corridor.grid.centre(goal.goal);
  CHECK(at.x() == Approx(15.0).margin(0.1));
  CHECK(std::abs(at.y()) < 0.1);
  CHECK(goal.goal_distance_m <= 15.0);
  CHECK(goal.goal_distance_m > 14.9);
  CHECK(goal.goal_clearance_m ==
        Approx(2.0).margin(1e-6));  // walls from |y| = 2.05, goal at |y| = 0.05
  CHECK(goal.reason.empty());
}

TEST_CASE("no goal when the corridor is closed or the vehicle boxed in, with the reason",
          "[local_map]") {
  SECTION("a wall across at 8 m") {
    Corridor corridor;
    corridor.wall_across(8.0);
    const GoalChoice goal = corridor.goal(15.0);
    CHECK_FALSE(goal.found);
    CHECK(goal.farthest_reachable_m == Approx(7.5).margin(0.15));
    CHECK_THAT(goal.reason,
               Catch::StartsWith("blocked: no free cell reachable at the 15 m horizon"));
    CHECK_THAT(goal.reason, Catch::Contains("7."));
  }
  SECTION("an obstacle at the vehicle") {
    Corridor corridor;
    corridor.occupied[corridor.grid.index(corridor.grid.cell_of(0.3, 0.0))] = kObstacle;
    const GoalChoice goal = corridor.goal(15.0);
    CHECK_FALSE(goal.found);
    CHECK_THAT(goal.reason, Catch::StartsWith("blocked: the vehicle stands within the inflation "
                                              "radius 0.5 m of an obstacle"));
  }
}

TEST_CASE("the map's parameters: defaults valid, problems name field, value and range",
          "[local_map]") {
  CHECK(LocalMapParams{}.validate().empty());
  LocalMapParams p;
  p.resolution_m = 0.0;
  CHECK(p.validate() == "map.resolution_m = 0 is outside [0.01, 1] m");
  p = LocalMapParams{};
  p.max_obstacle_height_m = 0.1;
  CHECK(p.validate() ==
        "map.max_obstacle_height_m = 0.1 is outside (min_obstacle_height_m = 0.2, 20] m");
  p = LocalMapParams{};
  p.inflation_radius_m = std::nan("");
  CHECK_THAT(p.validate(), Catch::StartsWith("map.inflation_radius_m = nan"));
  p = LocalMapParams{};
  p.vehicle_floor_min_points = 0;
  CHECK(p.validate() == "map.vehicle_floor_min_points = 0 is outside [1, 1000000]");
}

}  // namespace
}  // namespace flisp::baseline::test

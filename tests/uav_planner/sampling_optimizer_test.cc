// The dynamic-sampling optimiser (eq. (26)-(35), sampling_optimizer.h) through
// plan(): obstacles at the UAV's altitude push it aside; it never leaves the
// communication sphere and keeps r_safe from every point.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "components/uav_planner/cost_terms.h"
#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/initial_path.h"
#include "components/uav_planner/path_grid.h"
#include "components/uav_planner/sampling_optimizer.h"
#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

double max_sphere_distance(const UavPlan& plan) {
  ReferencePaths reference;
  build_reference_paths(straight_ugv_path(), kUp, ReferenceParams{}, reference);
  double worst = 0.0;
  for (std::size_t i = 0; i < plan.path_m.size(); ++i) {
    worst = std::max(worst, (plan.path_m[i] - reference.points[i].lowest).norm());
  }
  return worst;
}

TEST_CASE("eq. (26): the polar ring projected on the cross-section", "[uav_planner]") {
  std::vector<double> offsets;
  polar_candidate_offsets(1.0, 8, offsets);
  // sin(2 pi k / 8): 0, 0.707, 1, -0.707, -1 once each.
  REQUIRE(offsets.size() == 5);
  std::sort(offsets.begin(), offsets.end());
  CHECK(offsets[0] == Approx(-1.0));
  CHECK(offsets[1] == Approx(-std::sqrt(0.5)));
  CHECK(offsets[2] == Approx(0.0).margin(1e-12));
  CHECK(offsets[4] == Approx(1.0));
}

TEST_CASE("an empty corridor leaves the straight path at the desired altitude", "[uav_planner]") {
  PointSet floor;
  for (double x = 0; x < 30; x += 0.5) floor.add(x, 0.0, kFloorZ);
  const UavPlan plan = uav::plan(straight_ugv_path(), floor.view(), kUp, UavPlannerParams{});
  REQUIRE(plan.status == UavPlanStatus::ok);
  REQUIRE(plan.path_m.size() == 31);
  for (const Eigen::Vector3d& p : plan.path_m) {
    CHECK(p.y() == Approx(0.0).margin(1e-12));
    CHECK(p.z() == Approx(kFloorZ + 5.0));
  }
  CHECK(plan.optimizer.moves == 0);
  CHECK(plan.corridor_points == 0);
}

TEST_CASE("a pillar on the path at the UAV's altitude pushes the UAV aside", "[uav_planner]") {
  PointSet cloud;
  cloud.add_pillar(15.0, 0.0, 0.2, kFloorZ + 7.0);
  const UavPlannerParams params;
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, params);
  REQUIRE(plan.status == UavPlanStatus::ok);
  double largest_offset = 0.0;
  for (const Eigen::Vector3d& p : plan.path_m) largest_offset = std::max(largest_offset, std::abs(p.y()));
  CHECK(largest_offset >= params.safety.r_safe_m + 0.2 - 1e-9);
  CHECK(min_distance_to_polyline(cloud, plan.path_m) >= params.safety.r_safe_m);
  CHECK(max_sphere_distance(plan) <= params.reference.comm_radius_m + 1e-9);
  CHECK(plan.optimizer.moves > 0);
  // Far from the pillar the path is back over the UGV path.
  CHECK(std::abs(plan.path_m.front().y()) < 1e-9);
  CHECK(std::abs(plan.path_m.back().y()) < 1e-9);
  // Heights are not the optimiser's to change: no dive for a pillar.
  for (const Eigen::Vector3d& p : plan.path_m) CHECK(p.z() == Approx(kFloorZ + 5.0));
}

TEST_CASE("a person below the UAV's altitude changes nothing", "[uav_planner]") {
  PointSet cloud;
  cloud.add_pillar(12.0, 0.0, 0.25, kFloorZ + 1.8);  // a person on the UGV path
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.optimizer.moves == 0);
  CHECK(min_distance_to_polyline(cloud, plan.path_m) > 3.0);
}

TEST_CASE("walls of points on both sides too close: blocked, with the clearance", "[uav_planner]") {
  // Pillars every 0.4 m across the tunnel at x = 3 leave no gap the sphere reaches,
  // and less than safety.min_prefix_m before them.
  PointSet cloud;
  for (double y = -4.0; y <= 4.0; y += 0.4) cloud.add_pillar(3.0, y, 0.1, kFloorZ + 7.0);
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  CHECK(plan.status == UavPlanStatus::blocked);
  CHECK(plan.path_m.empty());
  CHECK(plan.reason.find("r_safe = 0.8") != std::string::npos);
}

TEST_CASE("random clutter: every ok or shortened path keeps r_safe and the sphere", "[uav_planner]") {
  std::srand(7);
  const UavPlannerParams params;
  int ok = 0;
  for (int trial = 0; trial < 30; ++trial) {
    PointSet cloud;
    for (int k = 0; k < 3; ++k) {
      const double x = 3.0 + 24.0 * std::rand() / RAND_MAX;
      const double y = -2.0 + 4.0 * std::rand() / RAND_MAX;
      cloud.add_pillar(x, y, 0.15, kFloorZ + 4.0 + 3.0 * std::rand() / RAND_MAX);
    }
    const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, params);
    if (plan.status == UavPlanStatus::blocked) continue;
    REQUIRE(plan.status != UavPlanStatus::invalid_input);
    ok += plan.status == UavPlanStatus::ok;
    CHECK(min_distance_to_polyline(cloud, plan.path_m) >= params.safety.r_safe_m);
    CHECK(max_sphere_distance(plan) <= params.reference.comm_radius_m + 1e-9);
  }
  CHECK(ok >= 20);
}

// Eq. (26)-(35) the plain way: every waypoint scored in every sweep, each cost
// term from its free function, distances to every kept point. optimise_path()
// skips waypoints whose neighbourhood did not change and points beyond the
// corridor radius; the path must be the same to the last bit.
std::vector<Eigen::Vector3d> plain_optimise(const ReferencePaths& reference,
                                            const SegmentNeighbours& neighbours,
                                            const UavPlannerParams& params,
                                            std::vector<Eigen::Vector3d> path, std::size_t& moves) {
  const std::vector<Eigen::Vector3d> initial = path;
  const auto score = [&](std::size_t i, const Eigen::Vector3d& zeta) {
    double violation = 0.0;
    CostTerms terms;
    const auto segment = [&](std::size_t j, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      const double d = neighbours.nearest_distance(j, a, b);
      terms.safety += safety_cost(d, params.safety.corridor_radius_m);
      violation += std::max(0.0, params.safety.r_safe_m - d);
    };
    if (i > 0) segment(i - 1, path[i - 1], zeta);
    if (i + 1 < path.size()) segment(i, zeta, path[i + 1]);
    const Eigen::Vector3d& start = i > 0 ? path[i - 1] : initial[i];
    const Eigen::Vector3d& end = i + 1 < path.size() ? path[i + 1] : initial[i];
    terms.smoothness = smoothness_cost(zeta, start, end);
    terms.progress = progress_reward(zeta, start, end);
    terms.height = height_cost(zeta, start, reference.up);
    return std::make_pair(violation, total_cost(terms, params.optimizer));
  };
  const auto better = [](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    if (a.first < b.first - 1e-12) return true;
    if (a.first > b.first + 1e-12) return false;
    return a.second < b.second - 1e-12;
  };
  const OptimizerParams& o = params.optimizer;
  const double sphere_sq = params.reference.comm_radius_m * params.reference.comm_radius_m;
  std::vector<double> offsets;
  double radius = o.initial_sample_radius_m;
  moves = 0;
  for (std::size_t sweeps = 0; sweeps < o.max_iterations && radius >= o.min_sample_radius_m; ++sweeps) {
    polar_candidate_offsets(radius, o.polar_samples, offsets);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const ReferencePoint& ref = reference.points[i];
      Eigen::Vector3d best = path[i];
      auto best_score = score(i, best);
      for (const double offset : offsets) {
        if (offset == 0.0) continue;
        const Eigen::Vector3d zeta = path[i] + offset * ref.lateral;
        if ((zeta - ref.lowest).squaredNorm() > sphere_sq) continue;
        const auto s = score(i, zeta);
        if (better(s, best_score)) {
          best_score = s;
          best = zeta;
        }
      }
      if (best != path[i]) {
        path[i] = best;
        ++moved;
      }
    }
    moves += moved;
    if (moved == 0) radius *= o.sample_radius_shrink;
  }
  return path;
}

TEST_CASE("optimise_path(): the plain optimiser's path, bit for bit, with fewer scorings",
          "[uav_planner]") {
  std::srand(11);
  const UavPlannerParams params;
  std::size_t skipped_any = 0;
  for (int trial = 0; trial < 20; ++trial) {
    PointSet cloud;
    for (int k = 0; k < 4; ++k) {
      const double x = 3.0 + 24.0 * std::rand() / RAND_MAX;
      const double y = -2.5 + 5.0 * std::rand() / RAND_MAX;
      cloud.add_pillar(x, y, 0.15, kFloorZ + 4.0 + 3.0 * std::rand() / RAND_MAX);
    }
    ReferencePaths reference;
    build_reference_paths(straight_ugv_path(), kUp, params.reference, reference);
    std::vector<Eigen::Vector3d> waypoints;
    initial_path(reference, params.reference.comm_radius_m, waypoints);
    PathGrid grid;
    grid.build(reference, params.reference.comm_radius_m + params.safety.corridor_radius_m, 1.0);
    CorridorReach band;
    band.uav_u_min = kFloorZ + params.safety.min_flight_height_m;
    band.uav_u_max = kFloorZ + params.reference.desired_height_m;
    band.lateral_reach_m = params.reference.comm_radius_m;
    band.corridor_radius_m = params.safety.corridor_radius_m;
    std::vector<CorridorPoint> corridor;
    gather_corridor_points(cloud.view(), grid, kUp, band, corridor);
    SegmentNeighbours neighbours;
    neighbours.build(reference, waypoints, corridor, params.reference.comm_radius_m,
                     params.safety.corridor_radius_m);
    std::size_t plain_moves = 0;
    const std::vector<Eigen::Vector3d> expected =
        plain_optimise(reference, neighbours, params, waypoints, plain_moves);
    const OptimizerReport report = optimise_path(reference, neighbours, params, waypoints);
    INFO("trial " << trial);
    CHECK(report.moves == plain_moves);
    REQUIRE(waypoints.size() == expected.size());
    for (std::size_t i = 0; i < waypoints.size(); ++i) CHECK(waypoints[i] == expected[i]);
    skipped_any += report.evaluations < report.sweeps * waypoints.size() * 5;
  }
  CHECK(skipped_any > 0);
}

}  // namespace
}  // namespace flisp::uav::test

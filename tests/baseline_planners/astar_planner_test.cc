// Method III (grid A*) end to end on synthetic OS1-64 scans of a 13 m tunnel,
// against the ray caster's truth, and on bad input.
#include "components/baseline_planners/astar_planner.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <string>

#include "components/path_metrics/path_metrics.h"
#include "tests/baseline_planners/path_checks.h"
#include "tests/baseline_planners/stage_statistics.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::baseline::test {
namespace {

using ugv::PlanStatus;
using ugv::test::make_tunnel_scan;
using ugv::test::TunnelScan;
using ugv::test::TunnelScanSpec;

BaselinePlan plan_on(const TunnelScan& scan, const AstarPlannerParams& params = {}) {
  return plan_astar(scan.view(), scan.specific_force_mps2(), params);
}

// A plan that reaches the horizon: from the vehicle's cell to within a cell of 30 m.
void check_reaches_horizon(const BaselinePlan& plan) {
  INFO(plan.reason);
  REQUIRE(plan.status == PlanStatus::ok);
  REQUIRE(plan.path_m.size() >= 2);
  CHECK(plan.path_m.front().head<2>().norm() < 0.1);
  CHECK(plan.path_m.back().head<2>().norm() == Approx(29.95).margin(0.1));
  CHECK(plan.goal_m.head<2>().isApprox(plan.path_m.back().head<2>()));
  CHECK_THAT(plan.reason, Catch::StartsWith("A*: "));
  CHECK(stage_names(plan.timings) ==
        std::vector<std::string>{"rasterization", "inflation", "search", "total"});
  double stages = 0.0;
  for (const auto& t : plan.timings) {
    CHECK(t.duration_ms >= 0.0);
    if (t.stage != "total") stages += t.duration_ms;
  }
  CHECK(stages <= plan.timings.back().duration_ms + 1e-6);
  CHECK(plan.search_effort > 0);
}

TEST_CASE("a straight tunnel: a straight path along the invert to the 30 m horizon", "[astar]") {
  const BaselinePlan plan = plan_on(make_tunnel_scan(TunnelScanSpec{}));
  check_reaches_horizon(plan);
  CHECK(plan.path_m.size() == 2);
  for (const Eigen::Vector3d& p : plan.path_m) {
    CHECK(std::abs(p.y()) < 0.1);
    CHECK(p.z() == Approx(-1.2).margin(0.03));  // on the floor under the LiDAR
  }
  CHECK(plan.smoothness_rad == 0.0);
  CHECK(plan.length_m == Approx(29.9).margin(0.01));
  CHECK(plan.obstacle_cells > 0);
  CHECK(plan.blocked_cells > plan.obstacle_cells);
}

TEST_CASE("a person on the axis 10 m ahead is passed with the inflation radius of clearance",
          "[astar]") {
  TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0, 0.25, 1.8});
  const TunnelScan scan = make_tunnel_scan(spec);
  const BaselinePlan plan = plan_on(scan);
  check_reaches_horizon(plan);
  // Path cells keep 0.7 m from obstacle cells; cells and segments are within about a
  // cell of the points they stand for.
  CHECK(min_distance_xy(plan.path_m, {10.0, 0.0}) > 0.25 + 0.7 - 0.15);
  CHECK(max_offset_from_axis_m(plan.path_m, spec, scan) < 2.2);
  CHECK(metrics::path_smoothness(plan.path_m) == Approx(plan.smoothness_rad).margin(0.05));
}

TEST_CASE("yawed, off-centre and in bends the path stays on the drivable invert", "[astar]") {
  TunnelScanSpec spec;
  SECTION("yawed 0.15 rad, 1 m left of the axis") {
    spec.yaw_rad = 0.15;
    spec.lateral_offset_m = 1.0;
  }
  SECTION("left bend, radius 100 m from 5 m") {
    spec.curve_radius_m = 100.0;
    spec.curve_start_x_m = 5.0;
  }
  SECTION("right bend, radius 100 m from 5 m") {
    spec.curve_radius_m = 100.0;
    spec.curve_start_x_m = 5.0;
    spec.curve_left = false;
  }
  const TunnelScan scan = make_tunnel_scan(spec);
  const BaselinePlan plan = plan_on(scan);
  check_reaches_horizon(plan);
  // The invert rises by 0.33 at ~2 m from the axis; inflation keeps 0.7 m from there.
  CHECK(max_offset_from_axis_m(plan.path_m, spec, scan) < 2.2);
}

TEST_CASE("an unorganized cloud gives the organized scan's plan", "[astar]") {
  const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  const BaselinePlan organized = plan_on(scan);
  const BaselinePlan shuffled = plan_on(ugv::test::unorganized(scan, 5));
  REQUIRE(shuffled.status == PlanStatus::ok);
  REQUIRE(shuffled.path_m.size() == organized.path_m.size());
  for (std::size_t i = 0; i < organized.path_m.size(); ++i) {
    CHECK(shuffled.path_m[i].isApprox(organized.path_m[i], 1e-6));
  }
}

TEST_CASE("a closed gate 15 m ahead: stopped, blocked, with the farthest reachable distance",
          "[astar]") {
  TunnelScanSpec spec;
  spec.gates.push_back({15.0, 0.4, 0.0, 0.0});
  const BaselinePlan plan = plan_on(make_tunnel_scan(spec));
  INFO(plan.reason);
  CHECK(plan.status == PlanStatus::stopped);
  CHECK_THAT(plan.reason, Catch::StartsWith("blocked: no free cell reachable at the 30 m horizon; "
                                            "the farthest reachable lies 1"));
  CHECK(plan.path_m.empty());
  CHECK(std::isnan(plan.goal_m.x()));
  CHECK(stage_names(plan.timings) ==
        std::vector<std::string>{"rasterization", "inflation", "search", "total"});
}

TEST_CASE("bad input: invalid input (or stopped without floor) with the reason, no path",
          "[astar]") {
  const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  const Eigen::Vector3d level = scan.specific_force_mps2();
  const AstarPlannerParams params;
  auto check_refused = [](const BaselinePlan& plan, PlanStatus status, const std::string& start) {
    INFO(plan.reason);
    CHECK(plan.status == status);
    CHECK_THAT(plan.reason, Catch::StartsWith(start));
    CHECK(plan.path_m.empty());
    CHECK(plan.timings.back().stage == "total");
  };
  SECTION("an empty cloud") {
    check_refused(plan_astar(ugv::CloudView{}, level, params), PlanStatus::invalid_input,
                  "cloud: ");
  }
  SECTION("a cloud of NaN points only") {
    std::vector<float> nan(3 * 2000, std::numeric_limits<float>::quiet_NaN());
    const auto view =
        ugv::CloudView::planar(nan.data(), nan.data() + 2000, nan.data() + 4000, 1, 2000, false);
    check_refused(plan_astar(view, level, params), PlanStatus::invalid_input, "cloud: ");
  }
  SECTION("NaN or zero specific force") {
    const Eigen::Vector3d nan_force(0.0, std::nan(""), 9.8);
    check_refused(plan_astar(scan.view(), nan_force, params), PlanStatus::invalid_input,
                  "specific force: ");
    check_refused(plan_astar(scan.view(), Eigen::Vector3d::Zero(), params),
                  PlanStatus::invalid_input, "specific force: ");
  }
  SECTION("invalid parameters") {
    AstarPlannerParams bad;
    bad.horizon_m = -1.0;
    check_refused(plan_astar(scan.view(), level, bad), PlanStatus::invalid_input,
                  "parameters: horizon_m = -1 is outside (0, 500] m");
    bad = AstarPlannerParams{};
    bad.map.resolution_m = 0.01;
    bad.horizon_m = 400.0;
    check_refused(plan_astar(scan.view(), level, bad), PlanStatus::invalid_input,
                  "parameters: the window of horizon_m = 400 m at map.resolution_m = 0.01 m has");
  }
  SECTION("no floor ahead: only the points above the LiDAR") {
    std::vector<float> xyz;
    scan.view().for_each([&](const Eigen::Vector3f& p, std::size_t) {
      if (p.allFinite() && p.z() > 0.0f) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    });
    const auto view = ugv::CloudView::interleaved(xyz.data(), 12, 12 * (xyz.size() / 3), 0, 4, 8, 1,
                                                  xyz.size() / 3, false);
    check_refused(plan_astar(view, level, params), PlanStatus::stopped,
                  "no floor seen ahead of the vehicle: 0 points");
  }
}

// Speed: baseline_astar_planner_test "[.benchmark]" (docs/baselines.md has a run).
TEST_CASE("A*: time per frame by stage", "[.benchmark]") {
  print_stage_statistics(
      "Method III, grid A*", 100, [](const TunnelScan& scan) { return plan_on(scan); }, std::cout);
}

}  // namespace
}  // namespace flisp::baseline::test

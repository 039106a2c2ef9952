// Method II (OMPL's Informed RRT*) end to end on synthetic OS1-64 scans of a 13 m
// tunnel: the stopping rule on S, repeatability from the seed, clearance, the
// time budget, and bad input.
#include "components/baseline_planners/rrt_planner.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <limits>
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

const TunnelScan& straight_scan() {
  static const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  return scan;
}

BaselinePlan plan_on(const TunnelScan& scan, const RrtPlannerParams& params = {}) {
  return plan_informed_rrt_star(scan.view(), scan.specific_force_mps2(), params);
}

void check_reaches_goal(const BaselinePlan& plan, const RrtPlannerParams& params) {
  INFO(plan.reason);
  REQUIRE(plan.status == PlanStatus::ok);
  REQUIRE(plan.path_m.size() >= 2);
  CHECK(plan.path_m.front().head<2>().norm() < 1e-9);  // the vehicle
  CHECK(plan.goal_m.head<2>().norm() == Approx(25.0).margin(0.15));
  CHECK((plan.path_m.back() - plan.goal_m).head<2>().norm() <= params.goal_tolerance_m + 1e-9);
  CHECK(plan.smoothness_rad < params.smoothness_threshold_rad);
  CHECK_THAT(plan.reason, Catch::StartsWith("Informed RRT*: "));
  CHECK(stage_names(plan.timings) ==
        std::vector<std::string>{"rasterization", "inflation", "search", "total"});
  // Edges are no longer than the steering range.
  for (std::size_t i = 0; i + 1 < plan.path_m.size(); ++i) {
    CHECK((plan.path_m[i + 1] - plan.path_m[i]).head<2>().norm() <= params.range_m + 1e-9);
  }
  CHECK(plan.search_effort > 0);
}

TEST_CASE("a straight tunnel: a path to the 25 m goal whose S is under 10 rad", "[rrt]") {
  const RrtPlannerParams params;
  const BaselinePlan plan = plan_on(straight_scan(), params);
  check_reaches_goal(plan, params);
  CHECK(max_offset_from_axis_m(plan.path_m, TunnelScanSpec{}, straight_scan()) < 2.2);
  for (const Eigen::Vector3d& p : plan.path_m)
    CHECK(p.z() == Approx(-1.2).margin(0.05));  // the invert's grade: none
  // S as the paper measures it, on the points published (on the floor, so 3D).
  CHECK(metrics::path_smoothness(plan.path_m) == Approx(plan.smoothness_rad).margin(0.1));
  CHECK(plan.length_m >= 24.9);
}

TEST_CASE("the same seed plans a frame identically; another seed differently", "[rrt]") {
  RrtPlannerParams params;
  const BaselinePlan first = plan_on(straight_scan(), params);
  const BaselinePlan again = plan_on(straight_scan(), params);
  REQUIRE(first.status == PlanStatus::ok);
  REQUIRE(again.path_m.size() == first.path_m.size());
  for (std::size_t i = 0; i < first.path_m.size(); ++i) CHECK(again.path_m[i] == first.path_m[i]);
  CHECK(again.search_effort == first.search_effort);

  params.seed = 2;
  const BaselinePlan other = plan_on(straight_scan(), params);
  REQUIRE(other.status == PlanStatus::ok);
  CHECK(other.path_m != first.path_m);
}

TEST_CASE("a person on the axis 10 m ahead is passed with the inflation radius of clearance",
          "[rrt]") {
  TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0, 0.25, 1.8});
  const TunnelScan scan = make_tunnel_scan(spec);
  const RrtPlannerParams params;
  const BaselinePlan plan = plan_on(scan, params);
  check_reaches_goal(plan, params);
  // Edges are checked every half cell against cells kept 0.7 m from obstacle cells.
  CHECK(min_distance_xy(plan.path_m, {10.0, 0.0}) > 0.25 + 0.7 - 0.15);
  CHECK(max_offset_from_axis_m(plan.path_m, spec, scan) < 2.2);
}

TEST_CASE("when the time budget runs out before S is low enough: degraded, with the path",
          "[rrt]") {
  RrtPlannerParams params;
  params.smoothness_threshold_rad = 1e-3;  // no random tree gives that
  params.max_planning_time_s = 0.2;
  const BaselinePlan plan = plan_on(straight_scan(), params);
  INFO(plan.reason);
  CHECK(plan.status == PlanStatus::degraded);
  CHECK_THAT(plan.reason, Catch::EndsWith(": the time budget ran out first"));
  CHECK_THAT(plan.reason, Catch::Contains(">= 0.001 rad"));
  CHECK(plan.path_m.size() >= 2);
  CHECK(plan.smoothness_rad >= 1e-3);
}

TEST_CASE("a closed gate 15 m ahead: stopped, blocked", "[rrt]") {
  TunnelScanSpec spec;
  spec.gates.push_back({15.0, 0.4, 0.0, 0.0});
  const BaselinePlan plan = plan_on(make_tunnel_scan(spec));
  INFO(plan.reason);
  CHECK(plan.status == PlanStatus::stopped);
  CHECK_THAT(plan.reason, Catch::StartsWith("blocked: no free cell reachable at the 25 m horizon"));
  CHECK(plan.path_m.empty());
  CHECK(plan.search_effort == 0);  // no search without a goal
}

TEST_CASE("bad input and parameters: invalid input with the reason, no path", "[rrt]") {
  const Eigen::Vector3d level = straight_scan().specific_force_mps2();
  SECTION("an empty cloud") {
    const BaselinePlan plan = plan_informed_rrt_star(ugv::CloudView{}, level, RrtPlannerParams{});
    CHECK(plan.status == PlanStatus::invalid_input);
    CHECK_THAT(plan.reason, Catch::StartsWith("cloud: "));
    CHECK(plan.path_m.empty());
  }
  SECTION("a cloud of NaN points only") {
    std::vector<float> nan(3 * 2000, std::numeric_limits<float>::quiet_NaN());
    const auto view = ugv::CloudView::planar(nan.data(), nan.data() + 2000, nan.data() + 4000, 1,
                                             2000, false);
    const BaselinePlan plan = plan_informed_rrt_star(view, level, RrtPlannerParams{});
    CHECK(plan.status == PlanStatus::invalid_input);
    CHECK_THAT(plan.reason, Catch::StartsWith("cloud: "));
    CHECK(plan.path_m.empty());
  }
  SECTION("a NaN specific force") {
    const BaselinePlan plan = plan_informed_rrt_star(
        straight_scan().view(), Eigen::Vector3d::Constant(std::nan("")), RrtPlannerParams{});
    CHECK(plan.status == PlanStatus::invalid_input);
    CHECK_THAT(plan.reason, Catch::StartsWith("specific force: "));
  }
  SECTION("parameters") {
    RrtPlannerParams bad;
    bad.range_m = 0.0;
    CHECK(bad.validate() == "range_m = 0 is outside (0, 1000] m");
    const BaselinePlan plan = plan_on(straight_scan(), bad);
    CHECK(plan.status == PlanStatus::invalid_input);
    CHECK(plan.reason == "parameters: range_m = 0 is outside (0, 1000] m");
    bad = RrtPlannerParams{};
    bad.goal_bias = 1.5;
    CHECK(bad.validate() == "goal_bias = 1.5 is outside [0, 1]");
    bad = RrtPlannerParams{};
    bad.map.inflation_radius_m = -1.0;
    CHECK(bad.validate() == "map.inflation_radius_m = -1 is outside [0, 10] m");
    CHECK(RrtPlannerParams{}.validate().empty());
  }
}

// Speed: baseline_rrt_planner_test "[.benchmark]" (docs/baselines.md has a run).
TEST_CASE("Informed RRT*: time per frame by stage", "[.benchmark]") {
  print_stage_statistics(
      "Method II, Informed RRT*", 30, [](const TunnelScan& scan) { return plan_on(scan); },
      std::cout);
}

}  // namespace
}  // namespace flisp::baseline::test

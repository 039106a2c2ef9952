// plan() on bad input: parameters, NaN points, empty or broken UGV paths, a
// malformed cloud view. It never throws; the status and reason say what happened.
#include <catch2/catch.hpp>

#include <limits>

#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST_CASE("the default parameters are valid", "[uav_planner]") {
  CHECK(UavPlannerParams{}.validate().empty());
}

TEST_CASE("bad parameters are refused, naming the field", "[uav_planner]") {
  auto message = [](auto change) {
    UavPlannerParams p;
    change(p);
    return p.validate();
  };
  CHECK(message([](UavPlannerParams& p) { p.safety.r_safe_m = -1.0; }) ==
        "safety.r_safe_m = -1 is outside (0, 10] m");
  CHECK(message([](UavPlannerParams& p) { p.reference.comm_radius_m = kNaN; })
            .rfind("reference.comm_radius_m = nan", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.safety.corridor_radius_m = 0.5; })
            .rfind("safety.corridor_radius_m = 0.5 is outside [safety.r_safe_m = 0.8, 20]", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.optimizer.polar_samples = 2; })
            .rfind("optimizer.polar_samples = 2", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.optimizer.min_sample_radius_m = 2.0; })
            .rfind("optimizer.min_sample_radius_m = 2", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.gate.max_climb_slope = 0.0; })
            .rfind("gate.max_climb_slope = 0", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.reference.desired_height_m = 2.0; })
            .rfind("reference.desired_height_m = 2 is below safety.min_flight_height_m", 0) == 0);
  CHECK(message([](UavPlannerParams& p) { p.gate.lintel_min_height_m = 3.2; }) ==
        "gate.lintel_min_height_m = 3.2 m is below safety.min_flight_height_m + safety.r_safe_m + "
        "gate.dive_margin_m = 3.4 m: the UAV could not pass under such a lintel");
  CHECK_THROWS_AS(UavPlanner([] {
                    UavPlannerParams p;
                    p.safety.r_safe_m = 0.0;
                    return p;
                  }()),
                  std::invalid_argument);
}

TEST_CASE("plan() with bad parameters: invalid_input, the field in the reason", "[uav_planner]") {
  UavPlannerParams params;
  params.optimizer.alpha = -1.0;
  PointSet cloud;
  cloud.add(1, 1, 1);
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, params);
  CHECK(plan.status == UavPlanStatus::invalid_input);
  CHECK(plan.reason.rfind("parameters: optimizer.alpha = -1", 0) == 0);
  CHECK(plan.path_m.empty());
}

TEST_CASE("an empty UGV path: the UAV holds (blocked), with the reason", "[uav_planner]") {
  PointSet cloud;
  cloud.add(1, 1, 1);
  const UavPlan plan = uav::plan({}, cloud.view(), kUp, UavPlannerParams{});
  CHECK(plan.status == UavPlanStatus::blocked);
  CHECK(plan.reason.rfind("UAV holds: the UGV path has 0 points", 0) == 0);
}

TEST_CASE("a NaN in the UGV path or the up direction: invalid_input", "[uav_planner]") {
  PointSet cloud;
  cloud.add(1, 1, 1);
  std::vector<Eigen::Vector3d> path = straight_ugv_path();
  path[5].z() = kNaN;
  CHECK(uav::plan(path, cloud.view(), kUp, UavPlannerParams{}).status == UavPlanStatus::invalid_input);
  const UavPlan bad_up = uav::plan(straight_ugv_path(), cloud.view(), Eigen::Vector3d(kNaN, 0, 1),
                                   UavPlannerParams{});
  CHECK(bad_up.status == UavPlanStatus::invalid_input);
  CHECK(bad_up.reason.find("up direction") != std::string::npos);
}

TEST_CASE("NaN and infinite cloud points are skipped and counted; the rest still count",
          "[uav_planner]") {
  PointSet cloud;
  cloud.add_pillar(15.0, 0.0, 0.2, kFloorZ + 7.0);
  const std::size_t pillar = cloud.x.size();
  for (int k = 0; k < 100; ++k) cloud.add(kNaN, 0.0, 3.8);
  cloud.add(15.0, std::numeric_limits<double>::infinity(), 3.8);
  cloud.add(kNaN, kNaN, kNaN);
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.non_finite_points == 102);
  CHECK(plan.corridor_points > 0);
  CHECK(plan.corridor_points < pillar + 1);
  CHECK(min_distance_to_polyline(cloud, plan.path_m) >= 0.8);
  // Counted in non_finite_points, not in the summary: the component adds it to
  // its status and logs it only when it changes much.
  CHECK(plan.reason.find("non-finite") == std::string::npos);
}

TEST_CASE("a malformed cloud view: invalid_input", "[uav_planner]") {
  ugv::CloudView view;
  view.rows = 1;
  view.cols = 10;
  const UavPlan plan = uav::plan(straight_ugv_path(), view, kUp, UavPlannerParams{});
  CHECK(plan.status == UavPlanStatus::invalid_input);
  CHECK(plan.reason.rfind("cloud: ", 0) == 0);
}

TEST_CASE("the stages report their timings", "[uav_planner]") {
  PointSet cloud;
  cloud.add(1, 1, 1);
  const UavPlan plan = uav::plan(straight_ugv_path(), cloud.view(), kUp, UavPlannerParams{});
  for (const char* stage : {"input", "reference", "corridor", "gate", "neighbours", "optimise",
                            "check", "total"}) {
    CHECK(ugv::stage_duration_ms(plan.timings, stage) >= 0.0);
  }
}

}  // namespace
}  // namespace flisp::uav::test

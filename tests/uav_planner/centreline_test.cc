// P_h projected from the tunnel centreline (paper IV-B, reference_paths.h
// desired_from_centreline()): with the UGV path offset from the centreline to pass
// a person, P_h stays on the centreline and eq. (25) projects it into the
// communication sphere; without a usable centreline, P_h is the UGV path lifted.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/uav_planner/initial_path.h"
#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/uav_planner.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
constexpr double kOffsetM = 2.5;  // the UGV's lateral offset while it passes the person

// The tunnel centreline along +x on the floor, one point a metre, 0 to length_m.
std::vector<Eigen::Vector3d> centreline(double length_m = 30.0) { return straight_ugv_path(length_m); }

// The UGV path: on the centreline, then kOffsetM to the left from x = 11 to 19
// (ramps over 3 m each way) past a person at x = 15 on the centreline.
std::vector<Eigen::Vector3d> avoiding_path() {
  return {{0.0, 0.0, kFloorZ},  {8.0, 0.0, kFloorZ},  {11.0, kOffsetM, kFloorZ},
          {19.0, kOffsetM, kFloorZ}, {22.0, 0.0, kFloorZ}, {30.0, 0.0, kFloorZ}};
}

TEST_CASE("P_h on the centreline; eq. (25) projects it into the sphere where the UGV is off it",
          "[uav_planner]") {
  const ReferenceParams params;
  ReferencePaths reference;
  build_reference_paths(avoiding_path(), kUp, params, reference);
  REQUIRE(check_centreline(centreline(), kUp).empty());
  CHECK(desired_from_centreline(centreline(), params, reference) == reference.points.size());
  std::vector<Eigen::Vector3d> gamma;
  initial_path(reference, params.comm_radius_m, gamma);
  std::size_t projected = 0;
  for (std::size_t i = 0; i < reference.points.size(); ++i) {
    const ReferencePoint& p = reference.points[i];
    INFO("sample " << i << " at x = " << p.floor.x() << ", y = " << p.floor.y());
    // On the centreline lifted to 5 m, in the sample's cross-section.
    CHECK(p.desired.y() == Approx(0.0).margin(1e-9));
    CHECK(p.desired.z() == Approx(kFloorZ + params.desired_height_m));
    CHECK((p.desired - p.floor).dot(p.tangent) == Approx(0.0).margin(1e-9));
    const double from_lowest = (p.desired - p.lowest).norm();
    if (from_lowest <= params.comm_radius_m) {
      CHECK(gamma[i] == p.desired);
      continue;
    }
    // Eq. (25): on the sphere, on the line from P_lowest towards P_h.
    ++projected;
    CHECK((gamma[i] - p.lowest).norm() == Approx(params.comm_radius_m));
    const Eigen::Vector3d expected =
        p.lowest + params.comm_radius_m / from_lowest * (p.desired - p.lowest);
    CHECK((gamma[i] - expected).norm() < 1e-9);
    CHECK(gamma[i].y() < p.floor.y());  // towards the centreline
  }
  // Offset 2.5 m, 1.5 m higher: 2.9 m > r = 2.5 m wherever the UGV is beside the person.
  CHECK(projected >= 9);
}

TEST_CASE("plan(): a person passed on the left, the UAV stays nearer the centreline",
          "[uav_planner]") {
  PointSet cloud;
  cloud.add_pillar(15.0, 0.0, 0.3, kFloorZ + 1.8);  // the person
  const UavPlannerParams params;
  const UavPlan with = uav::plan(avoiding_path(), centreline(), cloud.view(), kUp, params);
  INFO(with.reason);
  REQUIRE(with.status == UavPlanStatus::ok);
  CHECK(with.centreline_points == with.path_m.size());
  CHECK(with.centreline_problem.empty());
  CHECK(with.projected_points >= 9);
  CHECK(with.reason.find("P_h from the centreline") != std::string::npos);

  const UavPlan without = uav::plan(avoiding_path(), cloud.view(), kUp, params);
  REQUIRE(without.status == UavPlanStatus::ok);
  CHECK(without.centreline_points == 0);
  CHECK(without.projected_points == 0);
  REQUIRE(without.path_m.size() == with.path_m.size());

  ReferencePaths reference;
  build_reference_paths(avoiding_path(), kUp, params.reference, reference);
  for (std::size_t i = 0; i < with.path_m.size(); ++i) {
    const ReferencePoint& p = reference.points[i];
    if (std::abs(p.floor.y() - kOffsetM) > 1e-9) continue;  // beside the person only
    INFO("waypoint " << i << " at x = " << p.floor.x());
    CHECK(with.path_m[i].y() < kOffsetM - 0.5);                       // leaning to the centreline
    CHECK(without.path_m[i].y() == Approx(kOffsetM).margin(1e-9));    // over the UGV
    CHECK((with.path_m[i] - p.lowest).norm() <= params.reference.comm_radius_m + 1e-9);
  }
}

TEST_CASE("P_h past the centreline's ends follows its end segments", "[uav_planner]") {
  const ReferenceParams params;
  ReferencePaths reference;
  build_reference_paths(straight_ugv_path(30.0), kUp, params, reference);
  // The centreline from x = 3 to 25, 0.4 m to the right.
  std::vector<Eigen::Vector3d> short_line;
  for (double x = 3.0; x <= 25.0 + 1e-9; x += 1.0) short_line.emplace_back(x, -0.4, kFloorZ);
  CHECK(desired_from_centreline(short_line, params, reference) == reference.points.size());
  for (const ReferencePoint& p : reference.points) {
    CHECK(p.desired.y() == Approx(-0.4));
    CHECK(p.desired.x() == Approx(p.floor.x()));
  }
  // A centreline that runs across the path is not extended: it crosses one cross-section.
  build_reference_paths(straight_ugv_path(30.0), kUp, params, reference);
  const std::vector<Eigen::Vector3d> across{{5.0, -3.0, kFloorZ}, {5.0, 3.0, kFloorZ}};
  CHECK(desired_from_centreline(across, params, reference) == 1);
}

TEST_CASE("an unusable centreline: P_h from the UGV path, and why", "[uav_planner]") {
  std::vector<Eigen::Vector3d> bad = centreline();
  bad[4].z() = NAN;
  CHECK(check_centreline(bad, kUp) == "centreline point 4 is not finite");
  CHECK(check_centreline({{1.0, 0.0, 0.0}}, kUp).find("1 points") != std::string::npos);
  CHECK(check_centreline({{1.0, 0.0, 0.0}, {1.0, 0.0, 2.0}}, kUp).find("no horizontal extent") !=
        std::string::npos);

  PointSet cloud;
  cloud.add(5.0, 8.0, 0.0);
  const UavPlan plan = uav::plan(avoiding_path(), bad, cloud.view(), kUp, UavPlannerParams{});
  REQUIRE(plan.status == UavPlanStatus::ok);
  CHECK(plan.centreline_points == 0);
  CHECK(plan.projected_points == 0);
  CHECK(plan.centreline_problem == "centreline point 4 is not finite");
  CHECK(plan.reason.find("P_h from the UGV path: centreline point 4 is not finite") != std::string::npos);
}

}  // namespace
}  // namespace flisp::uav::test

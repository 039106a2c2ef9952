// Eq. (25) and the reference paths it starts from (initial_path.h, reference_paths.h).
#include <catch2/catch.hpp>

#include "components/uav_planner/initial_path.h"
#include "components/uav_planner/reference_paths.h"
#include "tests/uav_planner/test_clouds.h"

namespace flisp::uav::test {
namespace {

TEST_CASE("eq. (25): a desired point inside the sphere is kept", "[uav_planner]") {
  const Eigen::Vector3d lowest(1.0, 2.0, 3.0);
  const Eigen::Vector3d desired(1.5, 2.0, 4.0);  // 1.118 m away
  CHECK(project_into_sphere(desired, lowest, 2.5) == desired);
  CHECK(project_into_sphere(lowest, lowest, 2.5) == lowest);
}

TEST_CASE("eq. (25): a desired point outside the sphere lands on it, on the line to it",
          "[uav_planner]") {
  const Eigen::Vector3d lowest(0.0, 0.0, 3.5);
  const Eigen::Vector3d desired(3.0, 0.0, 7.5);  // 5 m away along (0.6, 0, 0.8)
  const Eigen::Vector3d gamma = project_into_sphere(desired, lowest, 2.5);
  CHECK((gamma - lowest).norm() == Approx(2.5));
  CHECK(gamma.x() == Approx(1.5));
  CHECK(gamma.y() == Approx(0.0).margin(1e-12));
  CHECK(gamma.z() == Approx(3.5 + 2.0));
}

TEST_CASE("reference paths: resampled at the spacing, P_lowest and P_h lifted along up",
          "[uav_planner]") {
  ReferenceParams params;
  params.waypoint_spacing_m = 2.0;
  // Two UGV points 10 m apart: samples at 0, 2, ..., 10.
  const std::vector<Eigen::Vector3d> ugv{{0.0, 0.0, -1.2}, {10.0, 0.0, -1.2}};
  ReferencePaths reference;
  build_reference_paths(ugv, Eigen::Vector3d(0.0, 0.0, 2.0), params, reference);
  REQUIRE(reference.points.size() == 6);
  for (std::size_t i = 0; i < reference.points.size(); ++i) {
    const ReferencePoint& p = reference.points[i];
    CHECK(p.station_m == Approx(2.0 * i));
    CHECK(p.floor.x() == Approx(2.0 * i));
    CHECK(p.lowest.z() == Approx(-1.2 + 3.5));
    CHECK(p.desired.z() == Approx(-1.2 + 5.0));
    CHECK(p.tangent.isApprox(Eigen::Vector3d::UnitX()));
    CHECK(p.lateral.isApprox(Eigen::Vector3d::UnitY()));
  }
  std::vector<Eigen::Vector3d> gamma;
  initial_path(reference, 2.5, gamma);
  REQUIRE(gamma.size() == 6);
  CHECK(gamma[3] == reference.points[3].desired);  // 1.5 m above P_lowest: inside
  initial_path(reference, 1.0, gamma);
  CHECK((gamma[3] - reference.points[3].lowest).norm() == Approx(1.0));  // projected
}

TEST_CASE("reference paths: a tilted up direction lifts along it", "[uav_planner]") {
  const Eigen::Vector3d up = Eigen::Vector3d(0.0, 0.2, 1.0).normalized();
  ReferencePaths reference;
  build_reference_paths(straight_ugv_path(10.0), up, ReferenceParams{}, reference);
  REQUIRE(reference.points.size() == 11);
  const ReferencePoint& p = reference.points[4];
  CHECK((p.desired - p.floor).isApprox(5.0 * up));
  CHECK(p.tangent.dot(up) == Approx(0.0).margin(1e-12));
}

TEST_CASE("the UGV path is checked", "[uav_planner]") {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  CHECK(check_ugv_path(straight_ugv_path(), up).empty());
  CHECK(check_ugv_path({}, up).find("0 points") != std::string::npos);
  CHECK(check_ugv_path({{0, 0, 0}, {0, 0, 1}}, up).find("no horizontal extent") != std::string::npos);
  std::vector<Eigen::Vector3d> nan_path = straight_ugv_path();
  nan_path[3].y() = NAN;
  CHECK(check_ugv_path(nan_path, up) == "UGV path point 3 is not finite");
  CHECK(check_ugv_path(straight_ugv_path(), Eigen::Vector3d::Zero()).find("up direction") !=
        std::string::npos);
}

}  // namespace
}  // namespace flisp::uav::test

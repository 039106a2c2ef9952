// Floor, contact and clearance queries against analytic geometry.
#include "components/sim_world/world_queries.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/sim_world/test_worlds.h"

namespace flisp::sim {
namespace {

using test::arc;
using test::straight;

constexpr double kR = 6.5;  // the default section's radius

TEST_CASE("the floor of a circular invert is R - sqrt(R^2 - l^2)", "[queries]") {
  for (const World& world : {test::tunnel({straight(100.0)}), test::tunnel({arc(40.0, 90.0, true)}),
                             test::tunnel({arc(40.0, 90.0, false)})}) {
    const WorldQueries queries(world);
    for (double s : {5.0, 30.0, 55.0}) {
      for (double l : {-6.0, -3.0, -1.0, 0.0, 0.5, 2.0, 4.5, 6.2}) {
        INFO("s " << s << " l " << l);
        const Eigen::Vector3d above = queries.point_at(s, l, 2.0);
        const FloorContact floor = queries.floor_under(above);
        CHECK(floor.height_m == Approx(kR - std::sqrt(kR * kR - l * l)).margin(1e-9));
        CHECK(above.z() - floor.height_m == Approx(2.0));
        // On a circle the normal points at the centre, the tunnel's axis.
        const Eigen::Vector3d floor_point(above.x(), above.y(), floor.height_m);
        const Eigen::Vector3d to_axis = (queries.point_at(s, 0.0, kR) - floor_point).normalized();
        CHECK(floor.normal.dot(to_axis) == Approx(1.0).margin(1e-9));
        CHECK_FALSE(floor.water);
      }
    }
    CHECK(queries.axis_height_m() == kR);
  }
}

TEST_CASE("a slope raises the floor along the centreline and tilts its normal", "[queries]") {
  World world = test::tunnel({straight(100.0)});
  world.slope = 0.05;
  const WorldQueries queries(world);
  const FloorContact floor = queries.floor_under({40.0, 0.0, 10.0});
  CHECK(floor.height_m == Approx(2.0));
  CHECK(floor.normal.isApprox(Eigen::Vector3d(-0.05, 0.0, 1.0).normalized(), 1e-12));
  CHECK(queries.centreline_point(40.0).z() == Approx(2.0));
}

TEST_CASE("silt makes the floor flat at its depth", "[queries]") {
  World world = test::tunnel({straight(50.0), arc(60.0, 30.0, true)});
  world.section.silt_depth_m = 1.0;
  const WorldQueries queries(world);
  const double silt_half_width = std::sqrt(kR * kR - (kR - 1.0) * (kR - 1.0));
  for (double s : {10.0, 60.0}) {
    for (double l = -silt_half_width + 0.01; l < silt_half_width; l += 0.5) {
      const FloorContact floor = queries.floor_under(queries.point_at(s, l, 1.0));
      CHECK(floor.height_m == Approx(queries.centreline_point(s).z()).margin(1e-12));
      CHECK(floor.normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
    }
  }
  // Beyond the silt the lining rises: its height above the silt surface.
  const FloorContact beyond = queries.floor_under(queries.point_at(10.0, 5.0, 1.0));
  CHECK(beyond.height_m == Approx(kR - std::sqrt(kR * kR - 25.0) - 1.0));
  CHECK(queries.point_at(10.0, 0.0, 0.0).z() == Approx(0.0));
}

TEST_CASE("the horseshoe invert is an arc of radius 2r; its sides arcs of 2r", "[queries]") {
  World world = test::tunnel({straight(50.0)});
  world.section.shape = CrossSection::Shape::kHorseshoe;
  const WorldQueries queries(world);
  const double r = kR;
  const double junction = 0.5 * (std::sqrt(7.0) - 1.0) * r;
  for (double l : {0.0, 1.0, -3.0, 5.0, junction - 1e-6}) {
    CHECK(queries.floor_under({10.0, l, 3.0}).height_m ==
          Approx(2.0 * r - std::sqrt(4.0 * r * r - l * l)).margin(1e-9));
  }
  for (double l : {junction + 0.05, 6.0, -6.3}) {
    const double a = std::abs(l);
    CHECK(queries.floor_under({10.0, l, 3.0}).height_m ==
          Approx(r - std::sqrt(4.0 * r * r - (a + r) * (a + r))).margin(1e-9));
  }
  // The junction is continuous; the crown is 2r above the invert.
  CHECK(queries.floor_under({10.0, junction, 3.0}).height_m ==
        Approx(0.5 * (3.0 - std::sqrt(7.0)) * r).margin(1e-9));
  const auto crown = queries.sphere_contact({10.0, 0.0, 2.0 * r - 0.2}, 0.5, 0.0);
  REQUIRE(crown);
  CHECK(crown->what == "wall");
  CHECK(crown->penetration_m == Approx(0.3));
  // At the springline the wall is r from the centreline.
  const auto side = queries.sphere_contact({10.0, r - 0.1, r}, 0.5, 0.0);
  REQUIRE(side);
  CHECK(side->penetration_m == Approx(0.4));
  CHECK(side->point.isApprox(Eigen::Vector3d(10.0, r, r), 1e-9));
}

TEST_CASE("water patches are flagged with their slip", "[queries]") {
  World world = test::tunnel({straight(100.0)});
  world.water.push_back({20.0, 30.0, -1.0, 2.0, 0.4});
  const WorldQueries queries(world);
  const FloorContact wet = queries.floor_under({25.0, 1.5, 1.0});
  CHECK(wet.water);
  CHECK(wet.wheel_slip == 0.4);
  CHECK_FALSE(queries.floor_under({25.0, 2.5, 1.0}).water);
  CHECK_FALSE(queries.floor_under({31.0, 0.0, 1.0}).water);
  CHECK(queries.floor_under({31.0, 0.0, 1.0}).wheel_slip == 0.0);
}

TEST_CASE("spheres touch the lining and the floor", "[queries]") {
  for (const World& world : {test::tunnel({straight(100.0)}), test::tunnel({arc(30.0, 120.0, false)})}) {
    const WorldQueries queries(world);
    CHECK_FALSE(queries.sphere_contact(queries.point_at(20.0, 0.0, kR), 3.0, 0.0));
    CHECK(queries.clearance(queries.point_at(20.0, 0.0, kR), 0.0) == Approx(kR));
    const auto wall = queries.sphere_contact(test::in_section(queries, 20.0, 6.0, kR), 1.0, 0.0);
    REQUIRE(wall);
    CHECK(wall->what == "wall");
    CHECK(wall->penetration_m == Approx(0.5));
    CHECK(wall->point.isApprox(test::in_section(queries, 20.0, kR, kR), 1e-9));
    const auto floor = queries.sphere_contact(queries.point_at(20.0, 0.0, 0.3), 0.5, 0.0);
    REQUIRE(floor);
    CHECK(floor->what == "floor");
    CHECK(floor->penetration_m == Approx(0.2));
    CHECK(queries.clearance(queries.point_at(20.0, 0.0, 0.3), 0.0) == Approx(0.3));
    // Outside the lining: deeper than the radius.
    const auto outside = queries.sphere_contact(test::in_section(queries, 20.0, kR + 0.5, kR), 0.2, 0.0);
    REQUIRE(outside);
    CHECK(outside->penetration_m == Approx(0.7));
    CHECK(queries.clearance(test::in_section(queries, 20.0, kR + 0.5, kR), 0.0) == 0.0);
  }
}

World gated_tunnel(double curve_radius_m) {
  World world = curve_radius_m > 0.0 ? test::tunnel({arc(curve_radius_m, 90.0, true)})
                                     : test::tunnel({straight(100.0)});
  Gate gate;
  gate.name = "g";
  gate.station_m = 50.0;
  gate.thickness_m = 0.5;
  gate.opening_width_m = 4.0;
  gate.opening_height_m = 3.5;
  world.gates.push_back(gate);
  return world;
}

TEST_CASE("gates touch a sphere except through their opening", "[queries]") {
  for (double radius : {0.0, 80.0}) {
    const WorldQueries queries(gated_tunnel(radius));
    INFO("curve radius " << radius);
    // Through the opening: clear.
    CHECK_FALSE(queries.sphere_contact(queries.point_at(49.8, 0.0, 1.5), 0.5, 0.0));
    CHECK_FALSE(queries.sphere_contact(queries.point_at(50.25, 0.0, 1.5), 0.5, 0.0));
    // Above the lintel, in front of the gate's face.
    const auto face = queries.sphere_contact(queries.point_at(49.8, 0.0, 4.5), 0.5, 0.0);
    REQUIRE(face);
    CHECK(face->what == "gate g");
    CHECK(face->penetration_m == Approx(0.3).margin(1e-9));
    CHECK(face->point.isApprox(queries.point_at(50.0, 0.0, 4.5), 1e-9));
    // Beside the opening, behind the gate.
    const auto behind = queries.sphere_contact(test::in_section(queries, 50.8, 3.0, 2.0), 0.5, 0.0);
    REQUIRE(behind);
    CHECK(behind->penetration_m == Approx(0.2).margin(radius > 0.0 ? 0.02 : 1e-9));
    // In the opening near its side and below its lintel.
    const auto side = queries.sphere_contact(test::in_section(queries, 50.25, 1.8, 1.5), 0.5, 0.0);
    REQUIRE(side);
    CHECK(side->penetration_m == Approx(0.3).margin(1e-9));
    CHECK(side->point.isApprox(test::in_section(queries, 50.25, 2.0, 1.5), 1e-9));
    const auto lintel = queries.sphere_contact(queries.point_at(50.25, 0.0, 3.2), 0.5, 0.0);
    REQUIRE(lintel);
    CHECK(lintel->penetration_m == Approx(0.2).margin(1e-9));
    // Diagonally in front of the lintel's edge: 0.3 m before the face, 0.4 m below the lintel.
    CHECK(queries.clearance(queries.point_at(49.7, 0.0, 3.1), 0.0) == Approx(0.5).margin(1e-9));
    const auto edge = queries.sphere_contact(queries.point_at(49.7, 0.0, 3.1), 0.6, 0.0);
    REQUIRE(edge);
    CHECK(edge->penetration_m == Approx(0.1).margin(1e-9));
    CHECK(edge->point.isApprox(queries.point_at(50.0, 0.0, 3.5), 1e-9));
  }
}

TEST_CASE("a closed gate blocks the whole section", "[queries]") {
  World world = gated_tunnel(0.0);
  world.gates[0].opening_width_m = 0.0;
  const WorldQueries queries(world);
  const auto contact = queries.sphere_contact({49.9, 0.0, 1.5}, 0.5, 0.0);
  REQUIRE(contact);
  CHECK(contact->what == "gate g");
  CHECK(contact->penetration_m == Approx(0.4));
  CHECK(queries.clearance({50.2, 0.0, 1.5}, 0.0) == 0.0);
}

TEST_CASE("people are obstacles where they are at the time", "[queries]") {
  World world = test::tunnel({straight(100.0)});
  Person walker;
  walker.name = "walker";
  walker.station_m = 30.0;
  walker.to_station_m = 40.0;
  walker.speed_mps = 1.0;
  world.people.push_back(walker);
  const WorldQueries queries(world);
  const Eigen::Vector3d at_35(35.0, 0.6, 1.0);
  CHECK_FALSE(queries.sphere_contact(at_35, 0.3, 0.0));
  const auto hit = queries.sphere_contact(at_35, 0.4, 5.0);
  REQUIRE(hit);
  CHECK(hit->what == "person walker");
  CHECK(hit->penetration_m == Approx(0.05));
  CHECK(hit->point.isApprox(Eigen::Vector3d(35.0, 0.25, 1.0), 1e-9));
  CHECK(queries.clearance(at_35, 5.0) == Approx(0.35));
  // Above the head.
  CHECK(queries.clearance({35.0, 0.0, 2.0}, 5.0) == Approx(0.2));
}

}  // namespace
}  // namespace flisp::sim

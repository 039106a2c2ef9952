// Clearance to each kind of obstacle, in a straight 13 m circular tunnel with
// one gate and one person, against distances worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/mission_monitor/obstacle_clearance.h"
#include "components/sim_world/world_queries.h"

using namespace flisp;

namespace {

sim::World tunnel() {
  sim::World world;
  world.name = "test";
  world.section = {sim::CrossSection::Shape::kCircular, 13.0, 0.0};
  world.segments = {{sim::Segment::Kind::kStraight, 100.0}};
  sim::Gate gate;
  gate.name = "g";
  gate.station_m = 50.0;
  gate.thickness_m = 0.5;
  gate.opening_width_m = 4.0;
  gate.opening_height_m = 3.5;
  world.gates = {gate};
  sim::Person person;
  person.name = "p";
  person.station_m = 30.0;
  person.lateral_m = 1.0;
  world.people = {person};
  return world;
}

// World point at a station, lateral offset and height above the floor.
Eigen::Vector3d at(double station, double lateral, double height) {
  return sim::WorldQueries(tunnel()).point_at(station, lateral, height);
}

}  // namespace

TEST_CASE("the wall is the lining above the floor, not the floor") {
  const mission::ObstacleClearance clearance(tunnel());
  // On the axis: 6.5 m to the lining all round.
  CHECK(clearance.at(at(20.0, 0.0, 6.5), 0.0).wall_m == Approx(6.5).margin(1e-3));
  // 5 m left of the axis (world y; x is the station, z the height above the invert).
  CHECK(clearance.at({20.0, 5.0, 6.5}, 0.0).wall_m == Approx(1.5).margin(1e-3));
  // Low on the centreline the floor is nearest; the wall begins where the
  // invert is 30 degrees steep: l = 6.5 sin 30 = 3.25, h = 6.5 (1 - cos 30).
  const double wall_foot_h = 6.5 * (1.0 - std::cos(M_PI / 6));
  CHECK(clearance.at(at(20.0, 0.0, 0.5), 0.0).wall_m ==
        Approx(std::hypot(3.25, wall_foot_h - 0.5)).margin(1e-3));
  // Outside the lining (in the rock): 0.
  CHECK(clearance.at({20.0, 7.0, 6.5}, 0.0).wall_m == 0.0);
}

TEST_CASE("the gate: its slab with the opening cut out") {
  const mission::ObstacleClearance clearance(tunnel());
  // 5 m before the gate, in line with the opening (2 m to its sides, 2.5 m below the lintel).
  CHECK(clearance.at(at(45.0, 0.0, 1.0), 0.0).gate_m == Approx(std::hypot(5.0, 2.0)).margin(1e-6));
  // In line with the gate's material: the face is 5 m away.
  CHECK(clearance.at(at(45.0, 3.0, 1.0), 0.0).gate_m == Approx(5.0).margin(1e-6));
  // Inside the opening: the nearest side.
  CHECK(clearance.at(at(50.2, 1.5, 1.0), 0.0).gate_m == Approx(0.5).margin(1e-6));
  // Above the lintel, within the slab: inside the gate.
  CHECK(clearance.at(at(50.2, 0.0, 4.0), 0.0).gate_m == 0.0);
  // A world without gates or people: infinitely far.
  sim::World empty = tunnel();
  empty.gates.clear();
  empty.people.clear();
  const mission::Clearances none = mission::ObstacleClearance(empty).at(at(45.0, 0.0, 1.0), 0.0);
  CHECK(std::isinf(none.gate_m));
  CHECK(std::isinf(none.person_m));
}

TEST_CASE("a person: the cylinder where they stand") {
  const mission::ObstacleClearance clearance(tunnel());
  // Beside them: 2 m to their axis, less their 0.25 m radius.
  CHECK(clearance.at(at(30.0, 3.0, 1.0), 0.0).person_m == Approx(1.75).margin(1e-6));
  // Above their 1.8 m head.
  CHECK(clearance.at(at(30.0, 1.0, 3.0), 0.0).person_m == Approx(1.2).margin(1e-6));
}

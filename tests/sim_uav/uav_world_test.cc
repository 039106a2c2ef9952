// UavModel in a real world (components/sim_world): crashes into the lining, a
// closed gate and a person, each reported with what was hit; start poses from
// tunnel coordinates.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>

#include "components/sim_uav/uav_model.h"
#include "components/sim_uav/uav_start.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim {
namespace {

// A straight circular tunnel of 8 m, a closed gate at station 30 and a person
// standing at station 12 on the centreline.
World test_world() {
  World w;
  w.name = "uav_test";
  w.section.diameter_m = 8.0;
  Segment straight;
  straight.length_m = 60.0;
  w.segments = {straight};
  Gate gate;
  gate.name = "g1";
  gate.station_m = 30.0;
  gate.opening_width_m = 0.0;
  w.gates = {gate};
  Person person;
  person.name = "p1";
  person.station_m = 12.0;
  w.people = {person};
  return w;
}

struct Flight {
  std::optional<Contact> contact;
  int reports = 0;
  UavState end;
};

// Flies at a constant world velocity from `start` for up to 20 s.
Flight fly_into(const WorldQueries& world, const Eigen::Vector3d& start,
                const Eigen::Vector3d& velocity) {
  UavModel uav(UavModelParams{}, start, 0.0,
               [&world](const Eigen::Vector3d& c, double r, double t) {
                 return world.sphere_contact(c, r, t);
               });
  UavSetpoint s;
  s.linear = velocity;
  Flight flight;
  double t = 0.0;
  for (int i = 0; i < 2000; ++i) {
    uav.command(s, t);
    t += 0.01;
    if (auto c = uav.step(0.01, t)) {
      ++flight.reports;
      if (!flight.contact) flight.contact = c;
    }
  }
  flight.end = uav.state();
  return flight;
}

TEST_CASE("flying sideways hits the lining", "[sim_uav]") {
  const WorldQueries world(test_world());
  const Flight f = fly_into(world, {5.0, 0.0, 3.0}, {0.0, 1.0, 0.0});
  REQUIRE(f.contact);
  CHECK(f.contact->what == "wall");
  CHECK(f.reports == 1);
  CHECK(f.end.crashed);
  // At 1 m below the axis the lining is sqrt(16 - 1) m from the centreline.
  CHECK(f.end.position.y() == Approx(std::sqrt(15.0) - 0.35).margin(0.05));
}

TEST_CASE("flying along the tunnel hits a closed gate", "[sim_uav]") {
  const WorldQueries world(test_world());
  const Flight f = fly_into(world, {20.0, 0.0, 3.0}, {2.0, 0.0, 0.0});
  REQUIRE(f.contact);
  CHECK(f.contact->what == "gate g1");
  CHECK(f.reports == 1);
  CHECK(f.end.position.x() == Approx(30.0 - 0.35).margin(0.05));
}

TEST_CASE("descending onto a person hits the person", "[sim_uav]") {
  const WorldQueries world(test_world());
  const Flight f = fly_into(world, {12.0, 0.0, 3.5}, {0.0, 0.0, -0.5});
  REQUIRE(f.contact);
  CHECK(f.contact->what == "person p1");
  CHECK(f.end.position.z() == Approx(1.8 + 0.35).margin(0.05));
}

TEST_CASE("a start pose in tunnel coordinates is placed above the floor there", "[sim_uav]") {
  const WorldQueries world(test_world());
  StartPose start;
  start.station_m = 10.0;
  start.lateral_m = 1.0;
  start.heading_rad = 0.3;
  start.height_m = 3.0;
  const WorldPose pose = pose_of_start(world, start);
  CHECK(pose.position.x() == Approx(10.0).margin(1e-9));
  CHECK(pose.position.y() == Approx(1.0).margin(1e-9));
  CHECK(pose.position.z() == Approx(4.0 - std::sqrt(15.0) + 3.0).margin(0.02));
  CHECK(pose.yaw_rad == Approx(0.3));
}

}  // namespace
}  // namespace flisp::sim

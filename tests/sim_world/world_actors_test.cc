// People standing and walking back and forth.
#include "components/sim_world/world_actors.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "components/sim_world/world_queries.h"
#include "tests/sim_world/test_worlds.h"

namespace flisp::sim {
namespace {

using test::arc;
using test::straight;

TEST_CASE("a walking person goes to the end of the line and back", "[actors]") {
  World world = test::tunnel({straight(100.0)});
  Person walker;
  walker.station_m = 10.0;
  walker.lateral_m = 0.0;
  walker.to_station_m = 20.0;
  walker.to_lateral_m = 0.0;
  walker.speed_mps = 1.0;
  walker.radius_m = 0.3;
  walker.height_m = 1.7;
  world.people.push_back(walker);
  const struct {
    double t_s, station_m;
  } expected[] = {{0.0, 10.0}, {5.0, 15.0}, {10.0, 20.0}, {15.0, 15.0},
                  {20.0, 10.0}, {25.0, 15.0}, {33.0, 17.0}, {-5.0, 15.0}};
  for (const auto& e : expected) {
    INFO("t " << e.t_s);
    const std::vector<Cylinder> people = people_at(world, e.t_s);
    REQUIRE(people.size() == 1);
    CHECK(people[0].base.isApprox(Eigen::Vector3d(e.station_m, 0.0, 0.0), 1e-12));
    CHECK(people[0].radius_m == 0.3);
    CHECK(people[0].height_m == 1.7);
  }
}

TEST_CASE("people stand on the floor, across and along curves", "[actors]") {
  World world = test::tunnel({straight(10.0), arc(50.0, 90.0, false)});
  Person standing;
  standing.station_m = 30.0;
  standing.lateral_m = 2.0;
  standing.to_station_m = 30.0;
  standing.to_lateral_m = 2.0;
  Person crossing;
  crossing.station_m = 40.0;
  crossing.lateral_m = -3.0;
  crossing.to_station_m = 40.0;
  crossing.to_lateral_m = 3.0;
  crossing.speed_mps = 0.5;
  world.people = {standing, crossing};
  world.slope = 0.01;
  const WorldQueries queries(world);
  for (double t : {0.0, 3.0, 6.0, 17.0}) {
    const std::vector<Cylinder> people = people_at(world, t);
    REQUIRE(people.size() == 2);
    CHECK(people[0].base.isApprox(queries.point_at(30.0, 2.0, 0.0), 1e-12));
    const double walked = std::fmod(0.5 * t, 12.0);
    const double lateral = -3.0 + (walked <= 6.0 ? walked : 12.0 - walked);
    CHECK(people[1].base.isApprox(queries.point_at(40.0, lateral, 0.0), 1e-12));
    CHECK(queries.floor_under(people[1].base).height_m == Approx(people[1].base.z()));
  }
}

}  // namespace
}  // namespace flisp::sim

// Reading world files: every key, its default and its unit.
#include "components/sim_world/world_file.h"

#include <cstdio>
#include <fstream>

#include <catch2/catch.hpp>

namespace flisp::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST_CASE("a world file with every key", "[world_file]") {
  const World world = parse_world(R"(
name: everything
description: all the keys
section: {shape: horseshoe, diameter_m: 11, silt_depth_m: 0.4}
slope_percent: 1.5
segments:
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 40, angle_deg: 90, turn: right}
  - {type: arc, radius_m: 30, angle_deg: 45, turn: left}
gates:
  - {name: g1, station_m: 10, thickness_m: 0.8, opening_width_m: 3, opening_height_m: 2.5, opening_lateral_m: -0.5}
people:
  - {name: p1, station_m: 15, lateral_m: 1, radius_m: 0.3, height_m: 1.7}
  - name: p2
    station_m: 30
    walk: {to_station_m: 40, to_lateral_m: -1, speed_mps: 1.2}
water:
  - {station_start_m: 5, station_end_m: 9, lateral_min_m: -2, lateral_max_m: 0.5, wheel_slip: 0.7}
ugv_start: {station_m: 2, lateral_m: 0.5, heading_deg: 180}
uav_start: {station_m: 3, lateral_m: -1, heading_deg: -90, height_m: 4}
)",
                                  "every.yaml");
  CHECK(world.name == "everything");
  CHECK(world.description == "all the keys");
  CHECK(world.section.shape == CrossSection::Shape::kHorseshoe);
  CHECK(world.section.diameter_m == 11.0);
  CHECK(world.section.silt_depth_m == 0.4);
  CHECK(world.slope == Approx(0.015));
  REQUIRE(world.segments.size() == 3);
  CHECK(world.segments[0].kind == Segment::Kind::kStraight);
  CHECK(world.segments[0].length_m == 20.0);
  CHECK(world.segments[1].kind == Segment::Kind::kArc);
  CHECK(world.segments[1].angle_rad == Approx(0.5 * kPi));
  CHECK(world.segments[1].length_m == Approx(20.0 * kPi));
  CHECK_FALSE(world.segments[1].left);
  CHECK(world.segments[2].left);
  REQUIRE(world.gates.size() == 1);
  CHECK(world.gates[0].name == "g1");
  CHECK(world.gates[0].thickness_m == 0.8);
  CHECK(world.gates[0].opening_lateral_m == -0.5);
  REQUIRE(world.people.size() == 2);
  CHECK(world.people[0].speed_mps == 0.0);
  CHECK(world.people[0].to_station_m == 15.0);
  CHECK(world.people[0].to_lateral_m == 1.0);
  CHECK(world.people[1].lateral_m == 0.0);
  CHECK(world.people[1].radius_m == 0.25);
  CHECK(world.people[1].to_station_m == 40.0);
  CHECK(world.people[1].to_lateral_m == -1.0);
  CHECK(world.people[1].speed_mps == 1.2);
  REQUIRE(world.water.size() == 1);
  CHECK(world.water[0].wheel_slip == 0.7);
  CHECK(world.ugv_start.heading_rad == Approx(kPi));
  CHECK(world.ugv_start.height_m == 0.0);
  CHECK(world.uav_start.heading_rad == Approx(-0.5 * kPi));
  CHECK(world.uav_start.height_m == 4.0);
}

TEST_CASE("defaults of a minimal world file", "[world_file]") {
  const World world = parse_world("name: m\nsegments: [{type: straight, length_m: 50}]\n", "m.yaml");
  CHECK(world.section.shape == CrossSection::Shape::kCircular);
  CHECK(world.section.diameter_m == 13.0);
  CHECK(world.section.silt_depth_m == 0.0);
  CHECK(world.slope == 0.0);
  CHECK(world.gates.empty());
  CHECK(world.people.empty());
  CHECK(world.water.empty());
  CHECK(world.ugv_start.station_m == 0.0);
  CHECK(world.uav_start.height_m == 3.0);
  // Unnamed objects are numbered; the UAV starts above the UGV unless told otherwise.
  const World named = parse_world(R"(
name: n
segments: [{type: straight, length_m: 50}]
gates: [{station_m: 10}, {station_m: 20}]
people: [{station_m: 5}]
ugv_start: {station_m: 7, heading_deg: 90}
)",
                                  "n.yaml");
  CHECK(named.gates[1].name == "gate1");
  CHECK(named.gates[1].opening_width_m == 4.0);
  CHECK(named.people[0].name == "person0");
  CHECK(named.uav_start.station_m == 7.0);
  CHECK(named.uav_start.heading_rad == Approx(0.5 * kPi));
  CHECK(named.uav_start.height_m == 3.0);
}

TEST_CASE("load_world_file reads a file and names it in errors", "[world_file]") {
  const std::string path = "sim_world_test_world.yaml";
  {
    std::ofstream file(path);
    file << "name: f\nsegments:\n  - {type: straight, length_m: -3}\n";
  }
  CHECK_THROWS_WITH(load_world_file(path),
                    Catch::StartsWith(path + ":3:32: segments[0].length_m: -3 is out of range"));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(load_world_file("no/such/world.yaml"),
                    Catch::StartsWith("no/such/world.yaml:1:1: cannot open"));
}

}  // namespace
}  // namespace flisp::sim

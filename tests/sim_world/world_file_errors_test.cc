// Bad world files: each message starts "FILE:LINE:COLUMN: " and names the key path.
#include <string>

#include <catch2/catch.hpp>

#include "components/sim_world/world_file.h"

namespace flisp::sim {
namespace {

struct BadWorld {
  std::string text;
  std::string prefix;     ///< the message's start: position and key path
  std::string mentions;   ///< and something it says
};

// A valid head to append bad parts to (two lines).
const std::string kHead = "name: bad\nsegments: [{type: straight, length_m: 100}]\n";

TEST_CASE("every bad world names where and what", "[world_file]") {
  const BadWorld cases[] = {
      {"name: [\n", "bad.yaml:2:1: ", "YAML syntax error"},
      {"name: a\n  b: c\n", "bad.yaml:2:4: ", "YAML syntax error"},
      {"", "bad.yaml:1:1: ", "expected a map, got nothing"},
      {"- 1\n- 2\n", "bad.yaml:1:1: ", "expected a map, got a list"},
      {"segments: [{type: straight, length_m: 1}]\n", "bad.yaml:1:1: ", "missing key 'name'"},
      {"name: x\n", "bad.yaml:1:1: ", "missing key 'segments'"},
      {"name: x\nsegments: []\n", "bad.yaml:2:11: segments: ", "at least one segment"},
      {"name: x\nsegments: {type: straight}\n", "bad.yaml:2:11: segments: ", "expected a list"},
      {kHead + "colour: red\n", "bad.yaml:3:1: colour: ", "unknown key; allowed: name, description"},
      {kHead + "name: again\n", "bad.yaml:3:1: name: ", "duplicate key (first at line 1)"},
      {kHead + "section: {diameter_m: 13, diameter_m: 12}\n", "bad.yaml:3:27: section.diameter_m: ",
       "duplicate key"},
      {kHead + "section: {diameter_m: big}\n", "bad.yaml:3:23: section.diameter_m: ",
       "expected a number, got 'big'"},
      {kHead + "section: {diameter_m: '13'}\n", "bad.yaml:3:23: section.diameter_m: ",
       "expected a number"},
      {kHead + "section: {diameter_m: .nan}\n", "bad.yaml:3:23: section.diameter_m: ",
       "expected a number"},
      {kHead + "section: {diameter_m: -13}\n", "bad.yaml:3:23: section.diameter_m: ",
       "-13 is out of range; allowed: [2, 50] m"},
      {kHead + "section: {shape: square}\n", "bad.yaml:3:18: section.shape: ",
       "expected one of circular, horseshoe, got 'square'"},
      {kHead + "section: {silt_depth_m: 7}\n", "bad.yaml:3:25: section.silt_depth_m: ",
       "allowed: [0, 6.5) m"},
      {kHead + "section: [13]\n", "bad.yaml:3:10: section: ", "expected a map, got a list"},
      {kHead + "slope_percent: 50\n", "bad.yaml:3:16: slope_percent: ", "allowed: [-20, 20] %"},
      {"name: x\nsegments:\n  - {type: straight}\n", "bad.yaml:3:5: segments[0]: ",
       "missing key 'length_m'"},
      {"name: x\nsegments:\n  - {type: curve, length_m: 5}\n", "bad.yaml:3:12: segments[0].type: ",
       "expected one of straight, arc"},
      {"name: x\nsegments:\n  - {type: straight, length_m: 10}\n  - {type: straight, radius_m: 5}\n",
       "bad.yaml:4:22: segments[1].radius_m: ", "not a key of a straight segment; allowed: type, length_m"},
      {"name: x\nsegments:\n  - {type: arc, radius_m: 10, angle_deg: 30, turn: left}\n",
       "bad.yaml:3:27: segments[0].radius_m: ", "allowed: [13, 100000] m"},
      {"name: x\nsegments:\n  - {type: arc, radius_m: 50, angle_deg: 0, turn: left}\n",
       "bad.yaml:3:42: segments[0].angle_deg: ", "allowed: (0, 360] deg"},
      {"name: x\nsegments:\n  - {type: arc, radius_m: 50, angle_deg: 30, turn: up}\n",
       "bad.yaml:3:52: segments[0].turn: ", "expected one of left, right"},
      {"name: x\nsegments:\n  - {type: arc, radius_m: 50, angle_deg: 30}\n", "bad.yaml:3:5: segments[0]: ",
       "missing key 'turn'"},
      {"name: x\nsegments:\n  - {type: straight, length_m: 90000}\n  - {type: arc, radius_m: 5000, angle_deg: 180, turn: left}\n",
       "bad.yaml:4:5: segments[1]: ", "makes the centreline 105708 m long; at most 100000 m in all"},
      {"name: x\nsegments:\n  - {type: straight, length_m: -5}\n",
       "bad.yaml:3:32: segments[0].length_m: ", "-5 is out of range; allowed: (0, 100000] m"},
      {kHead + "gates:\n  - {station_m: 99.8}\n", "bad.yaml:4:17: gates[0].station_m: ",
       "allowed: [0, 99.5]"},
      {kHead + "gates:\n  - {station_m: 50, opening_width_m: 14}\n",
       "bad.yaml:4:38: gates[0].opening_width_m: ", "14 is out of range; allowed: [0, 13) m (narrower than the tunnel)"},
      {kHead + "gates:\n  - {station_m: 50, opening_width_m: 12}\n",
       "bad.yaml:4:38: gates[0].opening_width_m: ", "starts above its top"},
      {kHead + "gates:\n  - {station_m: 50, opening_height_m: 12.9}\n",
       "bad.yaml:4:39: gates[0].opening_height_m: ", "outside the lining"},
      {kHead + "gates:\n  - {station_m: 50, opening_lateral_m: 5.5}\n",
       "bad.yaml:4:40: gates[0].opening_lateral_m: ", "outside the tunnel"},
      {kHead + "gates:\n  - {station_m: 50, thickness_m: 0}\n", "bad.yaml:4:34: gates[0].thickness_m: ",
       "allowed: (0, 10] m"},
      {kHead + "gates:\n  - {station_m: 50}\n  - {station_m: 50.2}\n",
       "bad.yaml:5:17: gates[1].station_m: ", "overlaps gate 'gate0'"},
      {kHead + "gates:\n  - {name: g, station_m: 10}\n  - {name: g, station_m: 20}\n",
       "bad.yaml:5:12: gates[1].name: ", "'g' is used twice"},
      {kHead + "gates:\n  - {station_m: 10, width_m: 3}\n", "bad.yaml:4:21: gates[0].width_m: ",
       "unknown key; allowed: name, station_m, thickness_m, opening_width_m"},
      {kHead + "people:\n  - {station_m: 10}\n  - {station_m: 20}\n  - {station_m: 30, radius_m: -0.3}\n",
       "bad.yaml:6:31: people[2].radius_m: ", "-0.3 is out of range; allowed: (0, 2] m"},
      {kHead + "people:\n  - {station_m: 120}\n", "bad.yaml:4:17: people[0].station_m: ",
       "allowed: [0, 100] m"},
      {kHead + "people:\n  - {station_m: 10, lateral_m: 6.4}\n", "bad.yaml:4:32: people[0].lateral_m: ",
       "not inside the tunnel"},
      {kHead + "people:\n  - {station_m: 10, lateral_m: 5.5, radius_m: 1.5}\n",
       "bad.yaml:4:32: people[0].lateral_m: ", "not inside the tunnel"},
      {kHead + "people:\n  - {station_m: 10}\n  - {lateral_m: 1}\n", "bad.yaml:5:5: people[1]: ",
       "missing key 'station_m'"},
      {kHead + "people:\n  - station_m: 10\n    walk: {to_station_m: 20}\n", "bad.yaml:5:11: people[0].walk: ",
       "missing key 'speed_mps'"},
      {kHead + "people:\n  - station_m: 10\n    walk: {to_station_m: 20, speed_mps: 0}\n",
       "bad.yaml:5:41: people[0].walk.speed_mps: ", "allowed: (0, 10] m/s"},
      {kHead + "people:\n  - station_m: 10\n    walk: {to_station_m: 20, to_lateral_m: -6.4, speed_mps: 1}\n",
       "bad.yaml:5:44: people[0].walk.to_lateral_m: ", "not inside the tunnel"},
      {kHead + "people:\n  - station_m: 10\n    walk: {to_station_m: 200, speed_mps: 1}\n",
       "bad.yaml:5:26: people[0].walk.to_station_m: ", "allowed: [0, 100] m"},
      {kHead + "water:\n  - {station_start_m: 90, station_end_m: 110}\n",
       "bad.yaml:4:42: water[0].station_end_m: ", "allowed: (90, 100] m"},
      {kHead + "water:\n  - {station_start_m: 20, station_end_m: 10}\n",
       "bad.yaml:4:42: water[0].station_end_m: ", "after station_start_m"},
      {kHead + "water:\n  - {station_start_m: 20, station_end_m: 30, lateral_max_m: 5}\n",
       "bad.yaml:4:61: water[0].lateral_max_m: ", "within the floor"},
      {kHead + "water:\n  - {station_start_m: 20, station_end_m: 30, lateral_min_m: 1, lateral_max_m: 0.5}\n",
       "bad.yaml:4:79: water[0].lateral_max_m: ", "above lateral_min_m"},
      {kHead + "water:\n  - {station_start_m: 20, station_end_m: 30, wheel_slip: 1.5}\n",
       "bad.yaml:4:58: water[0].wheel_slip: ", "allowed: [0, 1]"},
      {kHead + "ugv_start: {station_m: 101}\n", "bad.yaml:3:24: ugv_start.station_m: ",
       "101 is out of range; allowed: [0, 100] m"},
      {kHead + "ugv_start: {height_m: 1}\n", "bad.yaml:3:13: ugv_start.height_m: ",
       "unknown key; allowed: station_m, lateral_m, heading_deg"},
      {kHead + "ugv_start: {lateral_m: 5}\n", "bad.yaml:3:24: ugv_start.lateral_m: ", "allowed: [-3.25, 3.25] m"},
      {kHead + "uav_start: {lateral_m: 6, height_m: 6}\n", "bad.yaml:3:37: uav_start.height_m: ",
       "outside the lining"},
      {"name: x\nsection: {diameter_m: 2.5}\nsegments: [{type: straight, length_m: 9}]\n", "bad.yaml:1:1: ",
       "uav_start: the start 3 m above the floor at lateral 0 m is outside the lining; give uav_start"},
      {"name: x\nsection: {diameter_m: 2, silt_depth_m: 0.9}\nsegments: [{type: straight, length_m: 9}]\n"
       "people: [{station_m: 1}]\n",
       "bad.yaml:4:10: people[0]: ", "not inside the tunnel"},
      {kHead + "uav_start: {heading_deg: 400}\n", "bad.yaml:3:26: uav_start.heading_deg: ",
       "allowed: [-360, 360] deg"},
      {kHead + "description: [a]\n", "bad.yaml:3:14: description: ", "expected text, got a list"},
      {kHead + "people: 3\n", "bad.yaml:3:9: people: ", "expected a list, got '3'"},
      {kHead + "people:\n  - 3\n", "bad.yaml:4:5: people[0]: ", "expected a map, got '3'"},
      {kHead + "{a: 1}: 2\n", "bad.yaml:3:1: ", "a key must be a plain word"},
      {kHead + "people:\n  - {station_m: 10, radius_m:}\n", "bad.yaml:4:21: people[0].radius_m: ",
       "expected a number, got nothing"},
  };
  for (const BadWorld& bad : cases) {
    INFO(bad.text);
    std::string message = "(no error)";
    try {
      parse_world(bad.text, "bad.yaml");
    } catch (const WorldError& e) {
      message = e.what();
    }
    CHECK_THAT(message, Catch::StartsWith(bad.prefix));
    CHECK_THAT(message, Catch::Contains(bad.mentions));
  }
}

}  // namespace
}  // namespace flisp::sim

// Random mutations of a valid world file: the reader either accepts the text or
// throws a WorldError with a positioned message; what it accepts can be meshed and queried.
#include <cctype>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim {
namespace {

const char* const kValidWorld = R"(name: fuzz
description: every feature
section: {shape: horseshoe, diameter_m: 12, silt_depth_m: 0.3}
slope_percent: 0.5
segments:
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 40, angle_deg: 45, turn: left}
  - type: arc
    radius_m: 60
    angle_deg: 20
    turn: right
gates:
  - {name: g, station_m: 20, thickness_m: 0.5, opening_width_m: 4, opening_height_m: 3}
people:
  - {name: a, station_m: 12, lateral_m: 1}
  - name: b
    station_m: 40
    walk: {to_station_m: 50, to_lateral_m: -1, speed_mps: 1}
water:
  - {station_start_m: 5, station_end_m: 9, lateral_min_m: -1, lateral_max_m: 1, wheel_slip: 0.5}
ugv_start: {station_m: 2, heading_deg: 0}
uav_start: {station_m: 2, height_m: 3}
)";

std::string mutate(std::string text, std::mt19937* random) {
  static const std::string kAlphabet = "{}[]:,-#'\"\n\t &*!|>0123456789.eE+_abcxyz";
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(*random); };
  const int mutations = 1 + static_cast<int>(pick(4));
  for (int m = 0; m < mutations && !text.empty(); ++m) {
    const std::size_t at = pick(text.size());
    switch (pick(6)) {
      case 0:  // delete a few characters
        text.erase(at, 1 + pick(8));
        break;
      case 1:  // insert a character
        text.insert(at, 1, kAlphabet[pick(kAlphabet.size())]);
        break;
      case 2: {  // duplicate a line
        const std::size_t start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
        const std::size_t end = text.find('\n', at);
        const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start + 1);
        text.insert(start, line);
        break;
      }
      case 3:  // replace a digit by another number
        if (std::isdigit(static_cast<unsigned char>(text[at]))) {
          static const char* const kNumbers[] = {"0", "-1", "1e9", "-0.0001", "999999", "0.5", "1e-300"};
          text.replace(at, 1, kNumbers[pick(7)]);
        }
        break;
      case 4:  // change indentation
        text.insert(at, std::string(1 + pick(3), ' '));
        break;
      default:  // swap a character with its neighbour
        if (at + 1 < text.size()) std::swap(text[at], text[at + 1]);
        break;
    }
  }
  return text;
}

TEST_CASE("mutated world files are accepted or rejected with a WorldError", "[world_file][fuzz]") {
  REQUIRE_NOTHROW(parse_world(kValidWorld, "fuzz.yaml"));
  std::mt19937 random(20240611);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string text = mutate(kValidWorld, &random);
    try {
      const World world = parse_world(text, "fuzz.yaml");
      ++accepted;
      const WorldQueries queries(world);
      const Eigen::Vector3d start = queries.point_at(world.ugv_start.station_m, 0.0, 0.5);
      queries.sphere_contact(start, 0.5, 1.0);
      queries.floor_under(start);
      queries.clearance(start + Eigen::Vector3d(0.0, 0.0, 2.0), 3.0);
      const TriangleMesh mesh = build_world_mesh(world, 5.0, 16);
      CHECK_FALSE(mesh.triangles.empty());
    } catch (const WorldError& e) {
      ++rejected;
      const std::string message = e.what();
      if (message.rfind("fuzz.yaml:", 0) != 0) FAIL_CHECK(text << "\n-> " << message);
    } catch (const std::exception& e) {
      FAIL_CHECK(text << "\n-> not a WorldError: " << e.what());
    }
  }
  INFO("accepted " << accepted << ", rejected " << rejected);
  CHECK(accepted > 100);
  CHECK(rejected > 100);
}

}  // namespace
}  // namespace flisp::sim

// The models on a real world (components/sim_world): the circular invert's
// roll, no contact where the vehicle stands, a person in the way, and the
// true centreline ahead clipped at the tunnel's end.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "components/sim_ugv/centreline_ahead.h"
#include "components/sim_ugv/start_pose.h"
#include "components/sim_ugv/terrain.h"
#include "components/sim_ugv/ugv_model.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim::test {
namespace {

WorldQueries straight_world(const std::string& extra = "") {
  return WorldQueries(
      parse_world("name: t\n"
                  "section: {shape: circular, diameter_m: 13}\n"
                  "segments:\n"
                  "  - {type: straight, length_m: 50}\n"
                  "  - {type: arc, radius_m: 100, angle_deg: 30, turn: left}\n" +
                      extra,
                  "t.yaml"));
}

TEST_CASE("on a real circular tunnel: roll from the invert, and no contact standing there",
          "[sim_ugv]") {
  const WorldQueries world = straight_world();
  const WorldTerrain terrain(world);
  const double radius = 6.5;
  for (const double lateral : {-2.0, 0.0, 1.5, 3.0}) {
    INFO("lateral " << lateral);
    UgvModel model(UgvModelParams{}, terrain, 10.0, lateral, 0.0, 0.0);
    const double slope = std::atan(lateral / std::sqrt(radius * radius - lateral * lateral));
    CHECK(model.state().body.roll_rad == Approx(slope).margin(0.002));
    // Standing (and driving) on the floor is no collision.
    for (int i = 0; i < 200; ++i) {
      model.command({1.0, 0.0, false, model.state().t_s});
      CHECK_FALSE(model.step(0.01));
    }
  }
}

TEST_CASE("on a real tunnel: a person in the way stops the vehicle", "[sim_ugv]") {
  const WorldQueries world = straight_world("people:\n  - {name: anna, station_m: 6}\n");
  const WorldTerrain terrain(world);
  UgvModel model(UgvModelParams{}, terrain, 0.0, 0.0, 0.0, 0.0);
  int collisions = 0;
  std::string what;
  for (int i = 0; i < 1500; ++i) {
    model.command({1.0, 0.0, false, model.state().t_s});
    if (auto c = model.step(0.01)) {
      ++collisions;
      what = c->what;
    }
  }
  CHECK(collisions == 1);
  CHECK(what == "person anna");
  CHECK(model.state().x_m + 0.6 < 6.0 - 0.25 + 1e-6);  // short of the person's radius
}

TEST_CASE("the centreline ahead: every spacing, clipped at the end, either way", "[sim_ugv]") {
  const WorldQueries world = straight_world();
  const double length = world.world().end_station_m();
  const auto ahead = centreline_ahead(world, 10.0, true, 60.0, 1.0);
  REQUIRE(ahead.size() == 61);
  CHECK(ahead.front().position.isApprox(Eigen::Vector3d(10, 0, 0)));
  CHECK(ahead[40].position.isApprox(Eigen::Vector3d(50, 0, 0)));
  CHECK(ahead.back().station_m == Approx(70.0));
  CHECK(ahead.back().yaw_rad == Approx(20.0 / 100.0));  // 20 m into the 100 m arc
  const auto clipped = centreline_ahead(world, length - 5.5, true, 60.0, 1.0);
  REQUIRE(clipped.size() == 7);  // 0..5 m, then the end itself
  CHECK(clipped.back().station_m == Approx(length));
  const auto back = centreline_ahead(world, 30.0, false, 60.0, 2.0);
  REQUIRE(back.size() == 16);
  CHECK(back.back().station_m == Approx(0.0));
  CHECK(std::abs(back.front().yaw_rad) == Approx(M_PI));
}

TEST_CASE("every shipped world: the UGV starts on the floor and follows the centreline",
          "[sim_ugv]") {
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  REQUIRE(source != nullptr);
  int worlds = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(source) + "/config/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    ++worlds;
    INFO(entry.path().filename().string());
    const WorldQueries world(load_world_file(entry.path().string()));
    const WorldTerrain terrain(world);
    const StartPose& start = world.world().ugv_start;
    const PlanPose pose = plan_pose_of(world, start);
    UgvModel model(UgvModelParams{}, terrain, pose.x_m, pose.y_m, pose.yaw_rad, 0.0);
    const TunnelCoordinates at = world.locate(model.state().position);
    CHECK(at.station_m == Approx(start.station_m).margin(1e-6));
    CHECK(at.lateral_m == Approx(start.lateral_m).margin(1e-6));
    CHECK(model.state().position.z() ==
          Approx(world.floor_under(model.state().position).height_m).margin(0.02));
    // Pitch: the floor's slope along the heading (nose up negative).
    CHECK(model.state().body.pitch_rad ==
          Approx(-std::atan(world.world().slope * std::cos(start.heading_rad))).margin(1e-3));
    // Ten seconds along the centreline (steering onto it) touch neither wall
    // nor floor; gates and people may be in the way.
    for (int i = 0; i < 1000; ++i) {
      const UgvState& s = model.state();
      const TunnelCoordinates here = world.locate(s.position);
      const double side = std::cos(s.yaw_rad - here.heading_rad) >= 0.0 ? 1.0 : -1.0;
      const double error =
          std::remainder(s.yaw_rad - here.heading_rad - (side < 0 ? M_PI : 0.0), 2.0 * M_PI);
      model.command({1.0, -1.0 * error - 0.3 * side * here.lateral_m, false, s.t_s});
      if (const auto c = model.step(0.01)) {
        CHECK(c->what != "wall");
        CHECK(c->what != "floor");
      }
    }
  }
  CHECK(worlds >= 1);
}

}  // namespace
}  // namespace flisp::sim::test

// The mission spread over four processes (flisp launch
// config/missions/tunnel_processes.yaml) gives the result of the one-process
// mission (flisp run config/missions/tunnel.yaml): in lock-step, with the same
// seed, both drive the same tracks and plan the same cycles. Wall-clock
// figures (latencies, pace, CPU) differ and are not compared. DDS domain 199.
#include <catch2/catch.hpp>

#include <string>

#include "tests/mission/mission_run.h"

TEST_CASE("one process or four, the seeded lock-step mission gives the same result") {
  const std::string world = "straight_one_person";
  const flisp::test::MissionRun one = flisp::test::run_mission("run", "tunnel.yaml", world, 199);
  INFO(one.output.substr(one.output.size() > 4000 ? one.output.size() - 4000 : 0));
  REQUIRE(one.exit_status == 0);
  const flisp::test::MissionRun many =
      flisp::test::run_mission("launch", "tunnel_processes.yaml", world, 199);
  INFO(many.output.substr(many.output.size() > 4000 ? many.output.size() - 4000 : 0));
  REQUIRE(many.exit_status == 0);

  for (const char* field :
       {"outcome.reason", "distance.final_station_m", "duration.sim_s", "planners.ugv.cycles",
        "planners.ugv.successes", "planners.uav.cycles", "planners.uav.successes",
        "collisions.count", "path_quality.driven_tracks.ugv.length_m",
        "path_quality.driven_tracks.ugv.smoothness_rad", "path_quality.driven_tracks.uav.length_m",
        "path_quality.planned_paths.ugv.smoothness_rad.mean", "clearance.ugv.person.min_m",
        "clearance.uav.wall.min_m", "communication.outside_s", "ugv_cruise_speed_mps.mean"}) {
    INFO(field);
    const flisp::core::JsonNode& a = one.summary.at(field);
    const flisp::core::JsonNode& b = many.summary.at(field);
    CHECK(a.text == b.text);
    CHECK(a.number == b.number);
  }
}

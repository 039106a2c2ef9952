// mission/monitor in the closed-loop mission: the shipped config/missions/
// tunnel.yaml on the straight world, with a monitor of the test's own whose
// "end of the tunnel" is 8 m ahead of the start (end.margin_m 102 of 120 m).
// `flisp run` must exit 0 by itself once the UGV is there, and the JSON summary
// must hold every field with values a working mission gives. DDS domain 168.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "tests/support/child_process.h"

namespace {

using flisp::test::ChildProcess;
using flisp::core::JsonNode;
using namespace std::chrono_literals;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped mission with the test's monitor as the mission process's first
// component (where it is in the list does not matter to it), and flisp/health
// among the external topics (the framework publishes it, no component does).
std::string mission_with_monitor(const std::string& dir) {
  std::string yaml = read_file(flisp::test::source_path("config/missions/tunnel.yaml"));
  const std::string components = "  - name: mission\n    components:\n";
  const std::size_t at = yaml.find(components);
  REQUIRE(at != std::string::npos);
  const std::string monitor =
      "      - name: test_monitor\n"
      "        type: mission/monitor\n"
      "        params:\n"
      "          world: \"${world}\"\n"
      "          summary: {path: " + dir + "/summary.json}\n"
      "          end: {margin_m: 102, max_duration_s: 120, stall_timeout_s: 30}\n"
      // The planners still stop for a frame every few seconds; the follower holds then.
      "          cruise: {settle_s: 1}\n"
      "        remap: {progress: sim/ugv/progress, ugv_truth: sim/ugv/ground_truth,\n"
      "                uav_truth: sim/uav/ground_truth, ugv_status: ugv/status,\n"
      "                uav_status: uav/status, ugv_path: ugv/path, uav_path: uav/path,\n"
      "                ugv_setpoint: ugv/cmd_vel, uav_setpoint: uav/setpoint,\n"
      "                ugv_collision: sim/ugv/collision, uav_collision: sim/uav/collision,\n"
      "                health: flisp/health}\n";
  yaml.insert(at + components.size(), monitor);
  const std::regex external("\nexternal_topics: \\[");
  if (std::regex_search(yaml, external)) {
    if (yaml.find("flisp/health") == std::string::npos) {
      yaml = std::regex_replace(yaml, external, "\nexternal_topics: [flisp/health, ");
    }
  } else {
    yaml += "external_topics: [flisp/health]\n";
  }
  const std::string file = dir + "/tunnel.yaml";
  flisp::test::write_file(file, yaml);
  return file;
}

}  // namespace

TEST_CASE("the monitor ends the closed-loop mission when the UGV is at the end") {
  const std::string dir = flisp::test::make_temp_dir("monitor-mission");
  const std::string file = mission_with_monitor(dir);
  std::vector<std::string> command{flisp::test::flisp_program(), "run", file, "--domain", "168",
                                   "--world",
                                   flisp::test::source_path("config/worlds/straight.yaml")};
  // A monitor the mission ships with writes its summary beside the test's.
  if (read_file(file).find("\n  summary: {") != std::string::npos) {
    command.insert(command.end(), {"--summary", dir + "/shipped.json"});
  }
  ChildProcess run(command);
  const int status = run.wait_exit(300s);
  INFO(run.output());
  REQUIRE(status == 0);
  CHECK(run.output().find("ends the process: the UGV reached station") != std::string::npos);

  const JsonNode s = flisp::core::parse_json(read_file(dir + "/summary.json"));
  INFO(read_file(dir + "/summary.json"));
  CHECK(s.at("world.name").text == "straight");
  CHECK(s.at("world.length_m").number == 120.0);
  CHECK(s.at("outcome.reason").text == "reached_end");
  CHECK(s.at("outcome.exit_status").number == 0);
  CHECK(s.at("distance.start_station_m").number == Approx(10.0).margin(0.2));
  CHECK(s.at("distance.final_station_m").number >= 18.0);
  CHECK(s.at("distance.fraction").number >= 1.0);
  const double sim_s = s.at("duration.sim_s").number;
  CHECK(sim_s > 5.0);  // 8 m at most 1 m/s, after the first plan
  CHECK(sim_s < 120.0);
  CHECK(s.at("duration.wall_s").number > 0.0);
  CHECK(s.at("real_time.pace").number == Approx(sim_s / s.at("duration.wall_s").number));

  for (const std::string v : {"ugv", "uav"}) {
    INFO(v);
    const JsonNode& planner = s.at("planners." + v);
    // The LiDAR's 10 Hz frames, each planned.
    CHECK(planner.at("cycles").number >= 8.0 * sim_s);
    CHECK(planner.at("success_rate").number > 0.5);
    CHECK(planner.at("success_rate").number <= 1.0);
    CHECK(planner.at("latency_s.median").number > 0.0);
    CHECK(planner.at("latency_s.p99").number >= planner.at("latency_s.median").number);
    const JsonNode& track = s.at("path_quality.driven_tracks." + v);
    CHECK(track.at("length_m").number > 5.0);
    CHECK(track.at("smoothness_rad").number >= 0.0);
    CHECK(track.at("tortuosity").number >= 1.0);
    CHECK(s.at("path_quality.planned_paths." + v + ".paths").number >= 8.0 * sim_s);
    CHECK(s.at("path_quality.planned_paths." + v + ".tortuosity.mean").number >= 1.0);
    // Somewhere inside the 6.5 m radius tunnel, and no gates or people in it.
    CHECK(s.at("clearance." + v + ".wall.min_m").number > 0.0);
    CHECK(s.at("clearance." + v + ".wall.min_m").number < 6.5);
    CHECK(s.at("clearance." + v + ".gate.min_m").kind == JsonNode::Kind::kNull);
    CHECK(s.at("clearance." + v + ".person.min_m").kind == JsonNode::Kind::kNull);
    CHECK(s.at("holds." + v + ".episodes").number >= 1.0);  // before the first path
  }
  CHECK(s.at("path_quality.driven_tracks.ugv.tortuosity").number < 1.2);  // a straight tunnel
  CHECK(s.at("communication.observed_s").number == Approx(sim_s).margin(0.5));
  CHECK(s.at("communication.outside_s").number >= 0.0);
  CHECK(s.at("communication.outside_s").number <= s.at("communication.observed_s").number);
  CHECK(s.at("separation_m.min").number > 0.5);
  CHECK(s.at("collisions.ugv").number == 0);
  CHECK(s.at("ugv_cruise_speed_mps.samples").number > 0);
  CHECK(s.at("ugv_cruise_speed_mps.max").number <= 1.05);  // the mission's 1 m/s cruise
  const JsonNode& cpu = s.at("cpu.components");
  REQUIRE_FALSE(cpu.elements.empty());
  bool planner_seen = false;
  for (const JsonNode& component : cpu.elements) {
    planner_seen = planner_seen || component.at("name").text == "mission/ugv_planner";
    CHECK(component.at("mean").number >= 0.0);
  }
  CHECK(planner_seen);
}

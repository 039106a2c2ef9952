// What the monitor shows: the JSON rendering, the progress line and the
// summary, from a small record.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "components/mission_monitor/json_value.h"
#include "components/mission_monitor/mission_record.h"
#include "components/mission_monitor/progress_line.h"
#include "components/mission_monitor/summary_json.h"
#include "components/mission_monitor/summary_text.h"

using namespace flisp;
using namespace flisp::mission;
using Catch::Contains;

namespace {

sim::World straight() {
  sim::World world;
  world.name = "straight";
  world.section = {sim::CrossSection::Shape::kCircular, 13.0, 0.0};
  world.segments = {{sim::Segment::Kind::kStraight, 120.0}};
  return world;
}

// 20 s of a UGV driving 1 m/s from station 10 with the UAV 3 m above it (inside
// the communication sphere, 3.5 m above the UGV).
MissionRecord driven_record() {
  MissionRecord record(RecordParams{}, straight());
  record.setpoint(Vehicle::kUgv, 0.0, true, "no path received");
  record.setpoint(Vehicle::kUgv, 1.0, false, "");
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    const double x = 10.0 + t;
    record.progress(x);
    record.ugv_pose(t, {x, 0.0, 0.0}, 1.0);
    record.ugv_tilt(i == 100 ? 0.25 : 0.05);
    record.uav_pose(t, {x, 0.0, 3.0});
    if (i % 10 == 0) {
      record.planner_status(Vehicle::kUgv, CycleState::kOk, 0.040, "");
      record.planner_status(Vehicle::kUav, CycleState::kDegraded, 0.0006, "fallback");
      record.planned_path(Vehicle::kUgv, {{0, 0, 0}, {5, 0, 0}, {10, 0, 0}});
    }
  }
  record.collision({12.0, Vehicle::kUav, "wall", {1, 2, 3}, 0.01});
  record.health("mission", "lidar", 0.5);
  return record;
}

MissionFacts facts() {
  MissionFacts f;
  f.world_name = "straight";
  f.world_file = "config/worlds/straight.yaml";
  f.world_length_m = 120.0;
  f.end_station_m = 115.0;
  f.outcome = {EndReason::kMaxDuration, 81, "time is up"};
  f.sim_s = 20.0;
  f.wall_s = 10.0;
  return f;
}

}  // namespace

TEST_CASE("json: nested, ordered, escaped, null for NaN") {
  const std::string text =
      Json::object()
          .set("n", Json::number(0.25))
          .set("bad", Json::number(std::numeric_limits<double>::quiet_NaN()))
          .set("s", Json::text("a \"b\"\n"))
          .set("list", Json::array().push(Json::count(1)).push(Json::boolean(false)))
          .set("objects", Json::array().push(Json::object().set("k", Json::count(2))))
          .set("empty", Json::object())
          .render();
  CHECK(text ==
        "{\n"
        "  \"n\": 0.25,\n"
        "  \"bad\": null,\n"
        "  \"s\": \"a \\\"b\\\"\\n\",\n"
        "  \"list\": [1, false],\n"
        "  \"objects\": [\n"
        "    {\n"
        "      \"k\": 2\n"
        "    }\n"
        "  ],\n"
        "  \"empty\": {}\n"
        "}\n");
}

TEST_CASE("the progress line: bar, distance, times, latencies, separation, warnings") {
  MissionRecord record = driven_record();
  EndRule rule;
  rule.margin_m = 5.0;
  const MissionEnd end(rule, 120.0);  // ends at station 115
  const ProgressView view = progress_view(record, end, 20.0, 10.0);
  const std::string line = progress_line(view, 0);
  INFO(line);
  CHECK(line.rfind("[####................] 20.0/105.0 m 19%  sim 20.0 s  wall 10.0 s  pace 2.00x  "
                   "ugv 40 ms  uav 0.6 ms  sep 3.0 m",
                   0) == 0);
  CHECK_THAT(line, Contains("sep 3.0 m  | uav planner DEGRADED: fallback; 1 collision (last: uav "
                            "wall at 12.0 s)"));
  CHECK(progress_line(view, 30).size() == 30);
  // The latency window was taken: the next line has none.
  CHECK_THAT(progress_line(progress_view(record, end, 21.0, 11.0), 0), Contains("ugv -  uav -"));
}

TEST_CASE("the summary: JSON fields and the text lines") {
  const MissionRecord record = driven_record();
  const std::string json = summary_json(record, facts()).render();
  INFO(json);
  for (const char* field :
       {"\"world\"", "\"outcome\"", "\"exit_status\": 81", "\"covered_m\": 20,", "\"pace\": 2,",
        "\"kept_up\": true", "\"success_rate\": 1,", "\"median\": 0.04,", "\"driven_tracks\"",
        "\"planned_paths\"", "\"clearance\"", "\"communication\"", "\"outside_s\": 0,",
        "\"separation_m\"", "\"holds\"", "\"collisions\"", "\"ugv_cruise_speed_mps\"",
        "\"cpu\"", "\"name\": \"mission/lidar\"", "\"ugv_tilt_rad\"", "\"max\": 0.25,"}) {
    CHECK_THAT(json, Contains(field));
  }
  const std::string text = summary_text(record, facts());
  INFO(text);
  CHECK_THAT(text, Contains("mission summary, world 'straight': max_duration: time is up"));
  CHECK_THAT(text, Contains("20.0 of 105.0 m"));
  CHECK_THAT(text, Contains("21 cycles, 100.0 % OK or DEGRADED; latency median 40 ms"));
  CHECK_THAT(text, Contains("1; uav wall at 12.00 s"));
  CHECK_THAT(text, Contains("UGV at most 0.250 rad from level"));
}

TEST_CASE("the communication sphere: time outside it and separation, from the UAV's samples") {
  MissionRecord record(RecordParams{}, straight());  // sphere 3.5 m above the UGV, r 2.5 m
  record.uav_pose(0.0, {10, 0, 3});  // no UGV pose at or before it: nothing to measure against
  record.ugv_pose(0.5, {10, 0, 0}, 0.0);
  record.uav_pose(1.0, {10, 0, 3.5});  // at the centre
  record.uav_pose(2.0, {14, 0, 3.5});  // 4 m from it: outside
  record.uav_pose(3.0, {10, 0, 5.0});  // 1.5 m: inside again
  record.uav_pose(4.0, {10, 0, 5.0});
  CHECK(record.separation().count() == 0);  // the UGV's poses from 0.5 s to 4 s are not known yet
  record.ugv_pose(4.0, {10, 0, 0}, 0.0);
  CHECK(record.comm_observed_s() == 3.0);
  CHECK(record.comm_outside_s() == 1.0);  // the second between the samples at 2 and 3 s
  CHECK(record.comm_max_distance_m() == 4.0);
  CHECK(record.separation().count() == 4);
  CHECK(record.separation().min() == 3.5);
  CHECK(record.separation().max() == Approx(std::hypot(4.0, 3.5)));
}

TEST_CASE("separation: a UAV pose is measured against the UGV's of its own time, in either order") {
  const auto separation_of = [](bool ugv_first) {
    MissionRecord record(RecordParams{}, straight());
    record.ugv_pose(0.0, {10, 0, 0}, 0.0);
    record.uav_pose(0.0, {10, 0, 3});
    if (ugv_first) record.ugv_pose(1.0, {11, 0, 0}, 1.0);
    record.uav_pose(1.0, {11, 0, 4});
    if (!ugv_first) record.ugv_pose(1.0, {11, 0, 0}, 1.0);
    return record.separation().max();
  };
  CHECK(separation_of(true) == 4.0);
  CHECK(separation_of(false) == 4.0);
}

// flisp_mission_monitor's statistics, one piece at a time, on hand-made
// samples whose answers are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "components/mission_monitor/collision_log.h"
#include "components/mission_monitor/cpu_shares.h"
#include "components/mission_monitor/cruise_speed.h"
#include "components/mission_monitor/driven_track.h"
#include "components/mission_monitor/hold_record.h"
#include "components/mission_monitor/planned_paths.h"
#include "components/mission_monitor/planner_cycles.h"
#include "components/mission_monitor/sample_stats.h"

using namespace flisp::mission;

TEST_CASE("running stats: moments, extremes, and NaN when empty") {
  RunningStats stats;
  CHECK(std::isnan(stats.mean()));
  CHECK(std::isnan(stats.std()));
  CHECK(std::isnan(stats.min()));
  for (double v : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) stats.add(v);
  CHECK(stats.count() == 8);
  CHECK(stats.mean() == Approx(5.0));
  CHECK(stats.std() == Approx(2.0));  // the population standard deviation
  CHECK(stats.min() == 2.0);
  CHECK(stats.max() == 9.0);
}

TEST_CASE("percentiles interpolate between order statistics") {
  CHECK(std::isnan(percentile({}, 0.5)));
  CHECK(percentile({3.0, 1.0, 2.0}, 0.5) == 2.0);
  CHECK(percentile({1.0, 2.0, 3.0, 4.0}, 0.5) == Approx(2.5));
  CHECK(percentile({5.0}, 0.99) == 5.0);
  std::vector<double> hundred;
  for (int i = 1; i <= 101; ++i) hundred.push_back(i);
  CHECK(percentile(hundred, 0.99) == Approx(100.0));
  const Percentiles p = percentiles(hundred);
  CHECK(p.count == 101);
  CHECK(p.median == Approx(51.0));
  CHECK(p.max == 101.0);
}

TEST_CASE("planner cycles: OK and DEGRADED succeed, stale statuses carry no latency") {
  PlannerCycles planner;
  CHECK(std::isnan(planner.success_rate()));
  planner.add(CycleState::kOk, 0.010, "");
  planner.add(CycleState::kDegraded, 0.030, "fallback");
  planner.add(CycleState::kStopped, 0.020, "no tunnel");
  planner.add(CycleState::kStaleInput, 0.0, "no clouds");
  CHECK(planner.cycles() == 4);
  CHECK(planner.successes() == 2);
  CHECK(planner.success_rate() == Approx(0.5));
  CHECK(planner.count(CycleState::kStopped) == 1);
  CHECK(planner.latency().count == 3);
  CHECK(planner.latency().median == Approx(0.020));
  CHECK(planner.last_state() == CycleState::kStaleInput);
  CHECK(planner.last_reason() == "no clouds");
  CHECK(planner.take_window_median_s() == Approx(0.020));
  CHECK(std::isnan(planner.take_window_median_s()));  // nothing since
  planner.add(CycleState::kOk, 0.050, "");
  CHECK(planner.take_window_median_s() == Approx(0.050));
  CHECK(is_success(CycleState::kDegraded));
  CHECK_FALSE(is_success(CycleState::kInvalidInput));
  CHECK(std::string(to_string(CycleState::kInvalidInput)) == "INVALID_INPUT");
}

TEST_CASE("driven track: kept by distance, straight S 0 and tau 1, a right angle S pi/2") {
  DrivenTrack track(1.0);
  for (int i = 0; i <= 100; ++i) track.add({0.1 * i, 0.0, 0.0});  // 10 m at 10 cm steps
  CHECK(track.points().size() == 11);
  CHECK(track.length_m() == Approx(10.0));
  CHECK(track.smoothness_rad() == Approx(0.0).margin(1e-12));
  CHECK(track.tortuosity() == Approx(1.0));
  for (int i = 1; i <= 100; ++i) track.add({10.0, 0.1 * i, 0.0});
  CHECK(track.smoothness_rad() == Approx(M_PI / 2));
  CHECK(track.tortuosity() == Approx(20.0 / std::sqrt(200.0)));
  DrivenTrack standing(0.5);
  for (int i = 0; i < 50; ++i) standing.add({1.0, 2.0, 0.0});
  CHECK(standing.points().size() == 1);
  CHECK(std::isnan(standing.tortuosity()));
}

TEST_CASE("planned paths: S and tau per path, empty paths counted apart") {
  PlannedPaths paths;
  paths.add({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  paths.add({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  paths.add({});
  paths.add({{0, 0, 0}});
  CHECK(paths.paths() == 4);
  CHECK(paths.empty_paths() == 2);
  CHECK(paths.smoothness_rad().count() == 2);
  CHECK(paths.smoothness_rad().mean() == Approx(M_PI / 4));
  CHECK(paths.smoothness_rad().max() == Approx(M_PI / 2));
  CHECK(paths.tortuosity().max() == Approx(2.0 / std::sqrt(2.0)));
}

TEST_CASE("cruise speed: samples count once the follower moved for settle_s, holds restart it") {
  CruiseSpeed cruise(2.0);
  cruise.speed(0.0, 0.5);    // no command yet
  cruise.command(1.0, false);
  cruise.speed(2.0, 0.7);    // settling
  cruise.speed(3.0, 1.0);    // cruising
  cruise.command(3.5, false);  // still moving: the settle time runs on
  cruise.speed(4.0, 1.2);
  cruise.command(5.0, true);
  cruise.speed(5.5, 0.1);    // holding
  cruise.command(6.0, false);
  cruise.speed(7.0, 0.4);    // settling again
  cruise.speed(8.0, 0.8);
  CHECK(cruise.stats().count() == 3);
  CHECK(cruise.stats().mean() == Approx(1.0));
  CHECK(cruise.stats().min() == 0.8);
  CHECK(cruise.stats().max() == 1.2);
}

TEST_CASE("cruise speed: a command counts from the samples after it, whichever arrives first") {
  const auto count_with = [](bool command_first) {
    CruiseSpeed cruise(1.0);
    cruise.command(0.0, false);
    cruise.speed(1.5, 1.0);
    // A hold at 2 s and the sample at 2 s: the hold stops only later samples.
    if (command_first) cruise.command(2.0, true);
    cruise.speed(2.0, 1.0);
    if (!command_first) cruise.command(2.0, true);
    cruise.speed(2.5, 0.5);
    return cruise.stats().count();
  };
  CHECK(count_with(true) == 2);
  CHECK(count_with(false) == 2);
}

TEST_CASE("hold record: time, episodes and the first ones with their reason") {
  HoldRecord holds(1);
  holds.add(0.0, true, "no path received");
  holds.add(1.0, true, "no path received");
  holds.add(2.0, false, "");
  holds.add(3.0, true, "path stale (1.1 s old)");
  CHECK(holds.holding());
  CHECK(holds.reason() == "path stale (1.1 s old)");
  holds.add(3.5, false, "");
  CHECK_FALSE(holds.holding());
  CHECK(holds.hold_time_s() == Approx(2.5));
  CHECK(holds.episodes() == 2);
  REQUIRE(holds.first_episodes().size() == 1);
  CHECK(holds.first_episodes()[0].reason == "no path received");
  CHECK(holds.first_episodes()[0].duration_s == Approx(2.0));
}

TEST_CASE("collision log and CPU shares") {
  CollisionLog log(1);
  log.add({1.0, Vehicle::kUav, "wall", {1, 2, 3}, 0.01});
  log.add({2.0, Vehicle::kUgv, "person bob", {4, 5, 0}, 0.02});
  CHECK(log.count() == 2);
  CHECK(log.count(Vehicle::kUav) == 1);
  CHECK(log.first().size() == 1);
  CHECK(log.last().obstacle == "person bob");

  CpuShares cpu;
  cpu.add("mission", "lidar", 0.5);
  cpu.add("mission", "lidar", 0.7);
  cpu.add("mission", "clock", 0.1);
  CHECK(cpu.components().size() == 2);
  CHECK(cpu.components().at("mission/lidar").mean() == Approx(0.6));
  CHECK(cpu.total_mean() == Approx(0.7));
}

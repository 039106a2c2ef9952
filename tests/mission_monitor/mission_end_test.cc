// The mission's end rule: the end of the tunnel, a stall, the time limit, and
// which wins when several hold at once.
#include <catch2/catch.hpp>

#include "components/mission_monitor/mission_end.h"

using namespace flisp::mission;

namespace {
EndRule rule() {
  EndRule r;
  r.margin_m = 5.0;
  r.max_duration_s = 100.0;
  r.stall_timeout_s = 10.0;
  r.stall_distance_m = 0.5;
  return r;
}
}  // namespace

TEST_CASE("the mission ends at the end of the tunnel less the margin, with status 0") {
  MissionEnd end(rule(), 120.0);
  CHECK(end.end_station_m() == 115.0);
  CHECK_FALSE(end.check(0.0));  // not started
  end.start(2.0);
  end.progress(3.0, 10.0);
  CHECK_FALSE(end.check(3.0));
  end.progress(50.0, 114.9);
  CHECK_FALSE(end.check(50.0));
  end.progress(51.0, 115.0);
  const auto outcome = end.check(51.0);
  REQUIRE(outcome);
  CHECK(outcome->reason == EndReason::kReachedEnd);
  CHECK(outcome->exit_status == 0);
  CHECK(outcome->text == "the UGV reached station 115.0 m (the end, 120.0 m, less the 5.0 m "
                         "margin) after 49.0 s");
}

TEST_CASE("travelling towards station 0: the end is the margin, progress counts downwards") {
  CHECK(travel_direction(0.0) == 1);
  CHECK(travel_direction(3.14159) == -1);
  CHECK(travel_direction(-2.0) == -1);
  CHECK(travel_direction(1.5) == 1);
  MissionEnd end(rule(), 120.0, -1);
  CHECK(end.end_station_m() == 5.0);
  CHECK(end.along_m(100.0, 40.0) == 60.0);
  end.start(0.0);
  end.progress(0.0, 100.0);
  end.progress(8.0, 100.6);  // backwards: no progress
  CHECK_FALSE(end.check(9.9));
  CHECK(end.check(10.0)->reason == EndReason::kStalled);
  MissionEnd down(rule(), 120.0, -1);
  down.start(0.0);
  down.progress(0.0, 100.0);
  down.progress(8.0, 99.4);  // 0.6 m towards station 0: progress
  CHECK_FALSE(down.check(10.0));
  down.progress(90.0, 5.1);
  CHECK_FALSE(down.check(90.0));
  down.progress(91.0, 5.0);
  const auto outcome = down.check(91.0);
  REQUIRE(outcome);
  CHECK(outcome->reason == EndReason::kReachedEnd);
  CHECK(outcome->text == "the UGV reached station 5.0 m (the end, 0.0 m, less the 5.0 m "
                         "margin) after 91.0 s");
}

TEST_CASE("no progress for stall_timeout_s ends it with status 82") {
  MissionEnd end(rule(), 120.0);
  end.start(0.0);
  end.progress(0.0, 10.0);
  end.progress(5.0, 10.4);  // less than stall_distance_m: no progress
  CHECK_FALSE(end.check(9.9));
  end.progress(10.0, 10.6);  // progress: the stall clock restarts
  CHECK_FALSE(end.check(19.5));
  const auto outcome = end.check(20.0);
  REQUIRE(outcome);
  CHECK(outcome->reason == EndReason::kStalled);
  CHECK(outcome->exit_status == kExitStalled);
  CHECK(outcome->exit_status == 82);
  CHECK(outcome->text == "the UGV made no progress (0.5 m) for 10.0 s, at station 10.6 m");
}

TEST_CASE("without any progress report the stall counts from the start") {
  MissionEnd end(rule(), 120.0);
  end.start(1.0);
  CHECK_FALSE(end.check(10.9));
  const auto outcome = end.check(11.0);
  REQUIRE(outcome);
  CHECK(outcome->reason == EndReason::kStalled);
  CHECK(outcome->text ==
        "the UGV made no progress (0.5 m) for 10.0 s, no progress report arrived");
}

TEST_CASE("the time limit ends it with status 81; 0 means no limit") {
  EndRule limited = rule();
  limited.stall_timeout_s = 1000.0;
  MissionEnd end(limited, 120.0);
  end.start(10.0);
  end.progress(10.0, 10.0);
  CHECK_FALSE(end.check(109.9));
  const auto outcome = end.check(110.0);
  REQUIRE(outcome);
  CHECK(outcome->reason == EndReason::kMaxDuration);
  CHECK(outcome->exit_status == 81);
  CHECK(outcome->text == "the mission ran for its maximum of 100.0 s of simulated time, the UGV "
                         "at station 10.0 m of 115.0 m");

  limited.max_duration_s = 0.0;
  MissionEnd unlimited(limited, 120.0);
  unlimited.start(0.0);
  unlimited.progress(0.0, 10.0);
  CHECK_FALSE(unlimited.check(999.0));
}

TEST_CASE("reaching the end wins over a stall, a stall over the time limit") {
  MissionEnd end(rule(), 120.0);
  end.start(0.0);
  end.progress(0.0, 116.0);
  CHECK(end.check(200.0)->reason == EndReason::kReachedEnd);
  MissionEnd stalled(rule(), 120.0);
  stalled.start(0.0);
  stalled.progress(0.0, 10.0);
  CHECK(stalled.check(200.0)->reason == EndReason::kStalled);
  CHECK(std::string(to_string(EndReason::kMaxDuration)) == "max_duration");
}

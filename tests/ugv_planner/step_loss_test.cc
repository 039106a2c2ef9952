// Stage 10: the step-loss safety stop on synthetic reach sequences (steady, collapsing,
// noisy, jittering like the field's step loss, recovering).
#include "components/ugv_planner/step_loss.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

// Feeds 50 m, then a reach shrinking by rate_m per frame down to floor_m; returns the
// number of shrinking frames fed when the monitor stopped (0: it did not).
std::size_t collapse(StepLossMonitor& m, double rate_m, double floor_m = 0.0,
                     std::size_t max_frames = 100000) {
  m.update(50.0);
  for (std::size_t k = 1; k <= max_frames; ++k) {
    const double r = std::max(floor_m, 50.0 - rate_m * static_cast<double>(k));
    if (m.update(r).stopped) return k;
  }
  return 0;
}

TEST_CASE("a steady reach never stops", "[step_loss]") {
  StepLossMonitor m;
  for (int k = 0; k < 20000; ++k) {
    const StepLossStatus& s = m.update(48.0);
    REQUIRE_FALSE(s.stopped);
    REQUIRE(s.collapse_m == 0.0);
  }
  CHECK(m.status().frames == 20000);
  CHECK(m.reason().empty());
  CHECK(m.status().cause == StepLossCause::none);
}

TEST_CASE("a steady collapse stops after max(45, floor(42.30 m / rate) + 1) frames",
          "[step_loss]") {
  const StepLossParams params;
  CHECK(params.collapse_threshold_m == Approx(40.0 + std::log(10.0)));
  struct Case {
    double rate_m;
    std::size_t frames;
    double reach_m;
  };
  // 0.5 m/frame: 85 frames (42.5 m > 42.30), at 7.5 m; 0.2 m/frame: 212, at 7.6 m;
  // 0.9 m/frame: 48 frames (43.2 m), at 6.8 m.
  for (const Case& c : {Case{0.5, 85, 7.5}, Case{0.2, 212, 7.6}, Case{0.9, 48, 6.8}}) {
    StepLossMonitor m(params);
    CAPTURE(c.rate_m);
    CHECK(collapse(m, c.rate_m) == c.frames);
    const StepLossStatus& s = m.status();
    CHECK(s.cause == StepLossCause::reach_collapsed);
    CHECK(s.shrink_frames == c.frames);
    CHECK(s.stop_reach_m == Approx(c.reach_m));
    CHECK(s.collapse_m == Approx(50.0 - c.reach_m));
    // the prototype's form of the test, exp(accumulated - 40) > 10, holds at the stop and
    // not a frame earlier
    CHECK(std::exp(s.collapse_m - 40.0) > 10.0);
    CHECK(std::exp(s.collapse_m - c.rate_m - 40.0) <= 10.0);
    std::ostringstream expected;
    expected << "step loss: the path's reach collapsed from 50 m to " << c.reach_m << " m, by ";
    CHECK_THAT(m.reason(), Catch::StartsWith(expected.str()));
    CHECK_THAT(m.reason(), Catch::Contains("limits: 45 frames and 42.3026 m"));
  }
  // 0.95 m/frame: deep enough after 45 frames (42.75 m)
  StepLossMonitor fast;
  CHECK(collapse(fast, 0.95) == 45);
  CHECK(fast.status().stop_reach_m == Approx(7.25));
}

TEST_CASE("a deep but brief collapse does not stop; a slow creep does not count", "[step_loss]") {
  StepLossMonitor brief;  // 44 shrinking frames of 1 m, then the reach holds at 6 m
  CHECK(collapse(brief, 1.0, 6.0, 5000) == 0);
  CHECK(brief.status().collapse_m == Approx(44.0));
  CHECK(brief.status().shrink_frames == 44);

  StepLossMonitor creep;  // 0.099 m per frame is not "more than 0.1 m"
  CHECK(collapse(creep, 0.099, 5.5, 5000) == 0);
  CHECK(creep.status().collapse_m == 0.0);
  // ... but a reach under min_reach_m stops at once
  CHECK(collapse(creep, 0.099, 4.9, 5000) > 0);
  CHECK(creep.status().cause == StepLossCause::reach_too_short);
}

TEST_CASE("a collapse too fast for the 45 frames stops on min_reach_m", "[step_loss]") {
  StepLossMonitor m;
  CHECK(collapse(m, 1.5) == 31);  // 50 - 31 * 1.5 = 3.5 m < 5 m
  CHECK(m.status().cause == StepLossCause::reach_too_short);
  CHECK(m.status().stop_reach_m == Approx(3.5));
  CHECK_THAT(m.reason(), Catch::StartsWith("the path reaches only 3.5 m ahead, under "
                                           "min_reach_m = 5 m"));
  CHECK(std::string(to_string(m.status().cause)) == "reach_too_short");

  StepLossMonitor wall;  // the first frame of a run, facing a wall
  CHECK(wall.update(2.0).stopped);
}

TEST_CASE("noise of +-0.05 m never accumulates", "[step_loss]") {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  StepLossMonitor m;
  for (int k = 0; k < 100000; ++k) {
    const StepLossStatus& s = m.update(47.5 + noise(rng));
    REQUIRE_FALSE(s.stopped);
    REQUIRE(s.collapse_m == 0.0);
    REQUIRE(s.shrink_frames == 0);
  }
  for (int k = 0; k < 1000; ++k) REQUIRE(m.update(k % 2 ? 47.549 : 47.451).collapse_m == 0.0);
}

TEST_CASE("the field's step-loss jitter (2-3 m lost, then back) never stops", "[step_loss]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  StepLossMonitor m;
  double largest = 0.0;
  for (int k = 0; k < 100000; ++k) {
    // 50 m, or 2-3 m short on a vibrating frame; sometimes a few frames short in a row
    const double lost = unit(rng) < 0.4 ? 2.0 + unit(rng) : 0.0;
    const StepLossStatus& s = m.update(50.0 - lost);
    REQUIRE_FALSE(s.stopped);
    largest = std::max(largest, s.collapse_m);
  }
  CHECK(largest <= 3.0);
  // a sawtooth: drops of 0.2 m, crept back in steps of 0.05 m (never counted as growth);
  // the cap at the real drop keeps the collapse at 0.2 m
  StepLossMonitor saw;
  for (int k = 0; k < 20000; ++k) {
    const double r = 50.0 - (k % 5 == 1 ? 0.2 : k % 5 == 0 ? 0.0 : 0.05 * (5 - k % 5));
    REQUIRE_FALSE(saw.update(r).stopped);
    REQUIRE(saw.status().collapse_m <= 0.2 + 1e-9);
  }
}

TEST_CASE("a noisy collapse still stops on time", "[step_loss]") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  StepLossMonitor m;
  m.update(50.0);
  std::size_t k = 1;
  while (!m.update(50.0 - 0.5 * static_cast<double>(k) + noise(rng)).stopped) ++k;
  CHECK(k >= 84);
  CHECK(k <= 86);
  CHECK(m.status().cause == StepLossCause::reach_collapsed);
}

TEST_CASE("recovery: the stop clears after 10 frames reaching 20 m", "[step_loss]") {
  StepLossMonitor m;
  REQUIRE(collapse(m, 0.5) == 85);
  for (int k = 0; k < 9; ++k) REQUIRE(m.update(50.0).stopped);
  CHECK(m.status().clear_frames == 9);
  CHECK_THAT(m.reason(), Catch::Contains("(9 so far, now 50 m)"));
  CHECK(m.update(15.0).stopped);  // a frame short of 20 m restarts the count
  CHECK(m.status().clear_frames == 0);
  for (int k = 0; k < 9; ++k) REQUIRE(m.update(20.0).stopped);
  const StepLossStatus& s = m.update(20.0);
  CHECK_FALSE(s.stopped);
  CHECK(s.cause == StepLossCause::none);
  CHECK(s.collapse_m == 0.0);
  CHECK(s.shrink_frames == 0);
  CHECK(m.reason().empty());
  // running again, and a new collapse needs its own 45+ frames
  for (int k = 0; k < 100; ++k) REQUIRE_FALSE(m.update(50.0).stopped);
  CHECK(collapse(m, 0.5) == 85);

  StepLossMonitor wall;
  REQUIRE(wall.update(3.0).stopped);
  for (int k = 0; k < 9; ++k) REQUIRE(wall.update(25.0).stopped);
  CHECK_FALSE(wall.update(25.0).stopped);
}

TEST_CASE("reset() starts a new run", "[step_loss]") {
  StepLossMonitor m;
  REQUIRE(collapse(m, 0.5) == 85);
  m.reset();
  CHECK_FALSE(m.stopped());
  CHECK(m.status().frames == 0);
  CHECK(m.reason().empty());
  // no memory of the last reach: 7.5 m -> 7 m is one shrink, not a continuation
  CHECK_FALSE(m.update(7.5).stopped);
  CHECK_FALSE(m.update(7.0).stopped);
  CHECK(m.status().shrink_frames == 1);
  CHECK(m.status().collapse_m == Approx(0.5));
  CHECK(collapse(m, 0.5) == 85);
}

TEST_CASE("a reach that is not a distance stops", "[step_loss]") {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -1.0}) {
    StepLossMonitor m;
    m.update(50.0);
    const StepLossStatus& s = m.update(bad);
    CHECK(s.stopped);
    CHECK(s.reach_invalid);
    CHECK(s.reach_m == 0.0);
    CHECK(s.cause == StepLossCause::reach_too_short);
    CHECK_THAT(m.reason(), Catch::Contains("not a finite distance >= 0, taken as 0 m"));
  }
}

TEST_CASE("path_reach_m: the farthest x", "[step_loss]") {
  CHECK(path_reach_m({}) == 0.0);
  CHECK(path_reach_m({{1.5, 0, -1.2}, {30.0, 2.0, -1.1}, {28.0, 3.0, -1.0}}) == 30.0);
  CHECK(path_reach_m({{1.5, 0, -1.2}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}}) == 1.5);
  CHECK(path_reach_m({{-3.0, 0, 0}}) == 0.0);
}

TEST_CASE("StepLossParams::validate", "[step_loss][params]") {
  CHECK(StepLossParams{}.validate().empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StepLossParams p;
  p.shrink_threshold_m = nan;
  CHECK(p.validate() == "step_loss.shrink_threshold_m = nan is outside [0, 100] m");
  p = {};
  p.collapse_threshold_m = nan;
  CHECK(p.validate() == "step_loss.collapse_threshold_m = nan is outside [0, 1000] m");
  p = {};
  p.min_reach_m = -1.0;
  CHECK(p.validate() == "step_loss.min_reach_m = -1 is outside [0, 1000] m");
  p = {};
  p.resume_reach_m = nan;
  CHECK(p.validate() == "step_loss.resume_reach_m = nan is outside [min_reach_m = 5, 1000] m");
  p = {};
  p.resume_reach_m = 4.0;  // below min_reach_m: a stop would clear while still too short
  CHECK(p.validate() == "step_loss.resume_reach_m = 4 is outside [min_reach_m = 5, 1000] m");
  p = {};
  p.min_shrink_frames = 0;
  CHECK(p.validate() == "step_loss.min_shrink_frames = 0 is outside [1, 1000000]");
  p = {};
  p.resume_frames = 0;
  CHECK(p.validate() == "step_loss.resume_frames = 0 is outside [1, 1000000]");
  p = {};
  p.min_reach_m = 0.0;  // disables the single-frame rule
  CHECK(p.validate().empty());
  p.shrink_threshold_m = -0.1;
  CHECK_THROWS_AS(StepLossMonitor(p), std::invalid_argument);
  CHECK_THROWS_WITH(StepLossMonitor(p),
                    "step_loss.shrink_threshold_m = -0.1 is outside [0, 100] m");
}

}  // namespace
}  // namespace flisp::ugv

// GimbalModel: rate and acceleration limits, tilt end stops, command timeout.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/sim_gimbal/gimbal_model.h"

namespace flisp::sim {
namespace {

// Steps at 100 Hz for `duration_s`, commanding (pan, tilt) each step when `commanding`.
double run(GimbalModel& g, double t, double duration_s, double pan_rate, double tilt_rate,
           bool commanding = true) {
  const int steps = static_cast<int>(std::lround(duration_s / 0.01));
  for (int i = 0; i < steps; ++i) {
    if (commanding) g.command(pan_rate, tilt_rate, t);
    t += 0.01;
    g.step(0.01, t);
  }
  return t;
}

TEST_CASE("rates ramp up within the acceleration limit and stop at the rate limit",
          "[sim_gimbal]") {
  GimbalParams p;
  p.max_rate_radps = 1.0;
  p.max_accel_radps2 = 4.0;
  GimbalModel g(p);
  run(g, 0.0, 0.1, 5.0, 0.5);
  CHECK(g.pan_rate() == Approx(0.4).margin(1e-9));   // 4 rad/s^2 for 0.1 s
  CHECK(g.tilt_rate() == Approx(0.4).margin(1e-9));
  run(g, 0.1, 1.0, 5.0, 0.5);
  CHECK(g.pan_rate() == Approx(1.0));   // clamped to max_rate
  CHECK(g.tilt_rate() == Approx(0.5));  // as commanded
}

TEST_CASE("pan turns without limit and wraps; tilt stops at its end stops", "[sim_gimbal]") {
  GimbalParams p;
  p.max_rate_radps = 2.0;
  p.max_accel_radps2 = 100.0;
  p.tilt_min_rad = -0.3;
  p.tilt_max_rad = 1.2;
  GimbalModel g(p);
  double t = run(g, 0.0, 2.0, 2.0, 2.0);  // 4 rad of pan asked
  CHECK(g.pan() == Approx(std::remainder(4.0, 2.0 * M_PI)).margin(0.02));
  CHECK(g.pan() > -M_PI);
  CHECK(g.pan() <= M_PI);
  CHECK(g.tilt() == Approx(1.2));
  CHECK(g.tilt_rate() == 0.0);
  run(g, t, 2.0, 0.0, -2.0);
  CHECK(g.tilt() == Approx(-0.3));
  CHECK(g.tilt_rate() == 0.0);
}

TEST_CASE("without commands for command_timeout_s the head stops", "[sim_gimbal]") {
  GimbalParams p;
  p.command_timeout_s = 0.5;
  p.max_accel_radps2 = 6.0;
  GimbalModel g(p);
  double t = run(g, 0.0, 1.0, 1.0, 0.0);
  REQUIRE(g.pan_rate() == Approx(1.0));
  t = run(g, t, 0.45, 0.0, 0.0, false);
  CHECK(g.pan_rate() == Approx(1.0));  // the last command holds until the timeout
  t = run(g, t, 0.35, 0.0, 0.0, false);
  CHECK(g.pan_rate() == Approx(0.0).margin(1e-9));  // decelerated at 6 rad/s^2 (< 0.17 s)
  const double pan = g.pan();
  run(g, t, 1.0, 0.0, 0.0, false);
  CHECK(g.pan() == pan);
}

TEST_CASE("the head starts at its initial angles, tilt within the stops", "[sim_gimbal]") {
  GimbalParams p;
  p.initial_pan_rad = 1.0;
  p.initial_tilt_rad = 0.4;
  const GimbalModel g(p);
  CHECK(g.pan() == Approx(1.0));
  CHECK(g.tilt() == Approx(0.4));
}

}  // namespace
}  // namespace flisp::sim

// The head's rate controller: proportional and feed-forward terms, the UGV's
// yaw taken out of the pan feed-forward, saturation, anti-windup, deadband.
#include <catch2/catch.hpp>

#include "components/gimbal_tracker/gimbal_pid.h"

namespace flisp::tracker {
namespace {

AxisPidParams pi_params() {
  AxisPidParams p;
  p.kp = 4.0;
  p.ki = 1.0;
  p.max_rate = 1.5;
  p.max_integral = 0.2;
  p.deadband = 0.01;
  return p;
}

TEST_CASE("proportional and feed-forward terms add up", "[gimbal_tracker]") {
  AxisPid pid(pi_params());
  CHECK(pid.command(0.11, 0.3, 0.0) == Approx(0.3 + 4.0 * 0.1));  // beyond the 0.01 deadband
  CHECK(pan_feed_forward(0.2, 0.5) == Approx(-0.3));
  GimbalPid both(pi_params(), pi_params());
  const GimbalRates r = both.command(0.0, 0.0, pan_feed_forward(0.2, 0.5), 0.1, 0.02);
  CHECK(r.pan_rate == Approx(-0.3));
  CHECK(r.tilt_rate == Approx(0.1));
}

TEST_CASE("errors inside the deadband command nothing and do not integrate", "[gimbal_tracker]") {
  AxisPid pid(pi_params());
  for (int i = 0; i < 100; ++i) CHECK(pid.command(0.009, 0.0, 0.02) == 0.0);
  CHECK(pid.integral() == 0.0);
  CHECK(pid.command(-0.009, 0.25, 0.02) == Approx(0.25));
}

TEST_CASE("output saturates and the integral does not wind up meanwhile", "[gimbal_tracker]") {
  AxisPid pid(pi_params());
  for (int i = 0; i < 500; ++i) CHECK(pid.command(2.0, 0.0, 0.02) == Approx(1.5));
  CHECK(pid.integral() == 0.0);  // saturated all along: nothing integrated
  // Once on target the head does not overshoot on a stored integral.
  CHECK(pid.command(0.0, 0.0, 0.02) == Approx(0.0));
}

TEST_CASE("the integral removes a steady error and stays within its bound", "[gimbal_tracker]") {
  AxisPidParams p = pi_params();
  p.kp = 0.0;
  AxisPid pid(p);
  double out = 0.0;
  for (int i = 0; i < 1000; ++i) out = pid.command(0.05, 0.0, 0.02);
  CHECK(pid.integral() == Approx(0.2));
  CHECK(out == Approx(0.2));
  pid.reset();
  CHECK(pid.integral() == 0.0);
}

}  // namespace
}  // namespace flisp::tracker

#include <catch2/catch.hpp>

#include <cmath>

#include "components/controllers/ugv_stop_ramp.h"

namespace flisp::control {
namespace {

UgvCommand driving(double forward_mps, double yaw_rate_rps) {
  UgvCommand command;
  command.forward_mps = forward_mps;
  command.yaw_rate_rps = yaw_rate_rps;
  return command;
}

TEST_CASE("a hold brakes from the last command to rest at the braking limit, keeping the curvature",
          "[stop_ramp]") {
  UgvStopRamp ramp(0.8);
  ramp.track(driving(1.0, 0.2), 10.0);
  double previous = 1.0;
  double t = 10.0;
  int steps = 0;
  while (const auto command = ramp.brake(t += 0.05)) {
    ++steps;
    CHECK(previous - command->forward_mps <= 0.8 * 0.05 + 1e-12);  // never beyond the limit
    CHECK(command->forward_mps < previous);                         // always slowing
    CHECK(command->yaw_rate_rps / command->forward_mps == Approx(0.2));  // same curvature
    previous = command->forward_mps;
  }
  CHECK(steps == 24);  // 1 m/s at 0.8 m/s^2: 1.25 s of 0.05 s ticks, the last one at rest
  CHECK(previous < 0.8 * 0.05 + 1e-12);
  CHECK_FALSE(ramp.brake(t + 1.0));  // stays at rest
}

TEST_CASE("a stop ramps reverse speed towards zero too, and a vehicle at rest holds at once",
          "[stop_ramp]") {
  UgvStopRamp ramp(1.0);
  ramp.track(driving(-0.5, 0.0), 0.0);
  const auto first = ramp.brake(0.1);
  REQUIRE(first);
  CHECK(first->forward_mps == Approx(-0.4));
  CHECK_FALSE(ramp.brake(0.6));

  UgvStopRamp at_rest(1.0);
  CHECK_FALSE(at_rest.brake(0.0));  // never tracked
  at_rest.track(driving(0.0, 0.0), 0.0);
  CHECK_FALSE(at_rest.brake(0.05));
}

TEST_CASE("tracking again after a stop starts the next stop from the new command", "[stop_ramp]") {
  UgvStopRamp ramp(0.5);
  ramp.track(driving(1.0, 0.0), 0.0);
  REQUIRE(ramp.brake(0.5));
  ramp.track(driving(0.6, 0.0), 1.0);
  const auto command = ramp.brake(1.2);
  REQUIRE(command);
  CHECK(command->forward_mps == Approx(0.5));
}

}  // namespace
}  // namespace flisp::control

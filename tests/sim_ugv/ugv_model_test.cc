// The UGV model against floors with analytic answers (fake_terrain.h).
#include "components/sim_ugv/ugv_model.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "tests/sim_ugv/fake_terrain.h"

namespace flisp::sim::test {
namespace {

constexpr double kDt = 0.01;

// Drives for `seconds`, re-issuing the setpoint each step (stamped now, so it
// never times out); returns every step's state.
std::vector<UgvState> drive(UgvModel& model, double forward, double yaw_rate, double seconds,
                            bool hold = false) {
  std::vector<UgvState> states;
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) {
    model.command({forward, yaw_rate, hold, model.state().t_s});
    model.step(kDt);
    states.push_back(model.state());
  }
  return states;
}

TEST_CASE("straight drive reaches the commanded speed at the acceleration limit", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  p.max_accel_mps2 = 0.5;
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  const auto states = drive(model, 1.0, 0.0, 4.0);
  double previous = 0.0;
  for (const UgvState& s : states) {
    CHECK(s.wheel_speed_mps - previous <= p.max_accel_mps2 * kDt + 1e-12);
    previous = s.wheel_speed_mps;
  }
  CHECK(states[99].wheel_speed_mps == Approx(0.5).margin(1e-9));   // after 1 s
  CHECK(states[199].wheel_speed_mps == Approx(1.0).margin(1e-9));  // after 2 s
  CHECK(states.back().wheel_speed_mps == Approx(1.0).margin(1e-9));
  // 1 m while accelerating for 2 s, then 2 m at 1 m/s.
  CHECK(model.state().x_m == Approx(3.0).margin(0.01));
  CHECK(model.state().y_m == Approx(0.0).margin(1e-12));
  // The twist is the motion: 1 m/s along x, nothing else.
  CHECK(model.motion().velocity().x() == Approx(1.0).margin(1e-9));
  CHECK(model.motion().angular_velocity().norm() < 1e-12);
}

TEST_CASE("speed setpoints beyond the limits are clamped", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  drive(model, 10.0, 10.0, 10.0);
  CHECK(model.state().wheel_speed_mps == Approx(p.max_speed_mps));
  CHECK(model.state().yaw_rate_rps == Approx(p.max_yaw_rate_rps));
  drive(model, -10.0, 0.0, 10.0);
  CHECK(model.state().wheel_speed_mps == Approx(-p.max_reverse_speed_mps));
}

TEST_CASE("the yaw rate lags its setpoint: 63 % after one time constant", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  p.steering_time_constant_s = 0.8;
  p.steering_rate_limit_rps2 = 100.0;  // not binding here
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  const auto states = drive(model, 0.5, 0.4, 2.4);
  CHECK(states[79].yaw_rate_rps == Approx(0.4 * (1.0 - std::exp(-1.0))).epsilon(1e-6));
  CHECK(states.back().yaw_rate_rps == Approx(0.4 * (1.0 - std::exp(-3.0))).epsilon(1e-6));
}

TEST_CASE("the yaw rate changes no faster than the steering rate limit", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  p.steering_time_constant_s = 0.1;
  p.steering_rate_limit_rps2 = 0.2;
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  auto states = drive(model, 0.5, 0.5, 1.0);
  const auto back = drive(model, 0.5, -0.5, 1.0);
  states.insert(states.end(), back.begin(), back.end());
  double previous = 0.0;
  for (const UgvState& s : states) {
    CHECK(std::abs(s.yaw_rate_rps - previous) <= p.steering_rate_limit_rps2 * kDt + 1e-12);
    previous = s.yaw_rate_rps;
  }
  CHECK(states[99].yaw_rate_rps == Approx(0.2).margin(1e-9));  // limited all the way
  CHECK(states.back().yaw_rate_rps == Approx(0.0).margin(1e-9));
}

TEST_CASE("off the centreline of a circular invert the body rolls by the floor's slope",
          "[sim_ugv]") {
  FakeTerrain floor;
  const double radius = 6.5;
  floor.height = circular_invert(radius);
  for (const double lateral : {-2.5, -1.0, 0.0, 1.0, 2.0, 2.5}) {
    INFO("lateral " << lateral);
    UgvModel model(UgvModelParams{}, floor, 0.0, lateral, 0.0, 0.0);
    const double slope = std::atan(lateral / std::sqrt(radius * radius - lateral * lateral));
    CHECK(model.state().body.roll_rad == Approx(slope).margin(0.002));  // left up: roll +
    CHECK(model.state().body.pitch_rad == Approx(0.0).margin(1e-9));
    CHECK(model.state().position.z() == Approx(floor.height(0.0, lateral)).margin(0.02));
    // Driving along the tunnel keeps it so.
    drive(model, 1.0, 0.0, 3.0);
    CHECK(model.state().body.roll_rad == Approx(slope).margin(0.002));
  }
}

TEST_CASE("on a sloped floor the body pitches by the slope, nose up negative", "[sim_ugv]") {
  FakeTerrain floor;
  const double slope = 0.05;
  floor.height = [slope](double x, double) { return slope * x; };
  UgvModel uphill(UgvModelParams{}, floor, 10.0, 0.0, 0.0, 0.0);
  CHECK(-uphill.state().body.pitch_rad == Approx(std::atan(slope)).margin(1e-9));
  CHECK(uphill.state().body.roll_rad == Approx(0.0).margin(1e-9));
  CHECK(uphill.state().position.z() == Approx(0.5).margin(1e-9));
  UgvModel downhill(UgvModelParams{}, floor, 10.0, 0.0, M_PI, 0.0);
  CHECK(downhill.state().body.pitch_rad == Approx(std::atan(slope)).margin(1e-9));
  // Across the slope: rolled, not pitched (the floor rises to the right).
  UgvModel across(UgvModelParams{}, floor, 10.0, 0.0, M_PI / 2, 0.0);
  CHECK(across.state().body.roll_rad == Approx(-std::atan(slope)).margin(1e-9));
  CHECK(across.state().body.pitch_rad == Approx(0.0).margin(1e-9));
  // Climbing, the twist has the vertical speed of the slope.
  drive(uphill, 1.0, 0.0, 4.0);
  const Eigen::Vector3d v = uphill.motion().velocity();
  CHECK(v.z() / v.x() == Approx(slope).margin(1e-6));
}

TEST_CASE("wheel slip on water shortens the distance driven and drifts sideways", "[sim_ugv]") {
  FakeTerrain dry;
  FakeTerrain wet;
  wet.water_from_x_m = -100.0;
  wet.water_to_x_m = 100.0;
  wet.water_slip = 0.3;
  UgvModelParams p;
  p.lateral_slip_ratio = 0.0;
  UgvModel on_dry(p, dry, 0.0, 0.0, 0.0, 0.0);
  UgvModel on_wet(p, wet, 0.0, 0.0, 0.0, 0.0);
  drive(on_dry, 1.0, 0.0, 10.0);
  drive(on_wet, 1.0, 0.0, 10.0);
  CHECK(on_wet.state().body.wheel_slip == Approx(0.3));
  CHECK(on_wet.state().x_m == Approx(0.7 * on_dry.state().x_m).epsilon(1e-6));
  // The wheels (encoders) turn just as fast: the slip is not seen there.
  CHECK(on_wet.state().wheel_speed_mps == Approx(on_dry.state().wheel_speed_mps));

  p.lateral_slip_ratio = 0.3;
  UgvModel drifting(p, wet, 0.0, 0.0, 0.0, 0.0);
  UgvModel straight(p, dry, 0.0, 0.0, 0.0, 0.0);
  drive(drifting, 1.0, 0.0, 10.0);
  drive(straight, 1.0, 0.0, 10.0);
  CHECK(std::abs(drifting.state().y_m) > 1e-3);
  CHECK(straight.state().y_m == 0.0);
}

TEST_CASE("hold brakes within the brake limit and stays stopped", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  p.max_brake_mps2 = 1.5;
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  drive(model, 1.5, 0.2, 5.0);
  REQUIRE(model.state().wheel_speed_mps == Approx(1.5));
  const auto states = drive(model, 1.5, 0.2, 3.0, /*hold=*/true);
  double previous = 1.5;
  int stopped_at = -1;
  for (std::size_t i = 0; i < states.size(); ++i) {
    CHECK(previous - states[i].wheel_speed_mps <= p.max_brake_mps2 * kDt + 1e-12);
    CHECK(states[i].stopped_by_command);
    previous = states[i].wheel_speed_mps;
    if (stopped_at < 0 && previous == 0.0) stopped_at = static_cast<int>(i);
  }
  CHECK(stopped_at >= 99);  // 1.5 m/s at 1.5 m/s^2: one second
  CHECK(stopped_at <= 100);
  CHECK(states.back().wheel_speed_mps == 0.0);
  CHECK(std::abs(states.back().yaw_rate_rps) < 0.01);
}

TEST_CASE("a setpoint older than the timeout stops the vehicle", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  p.command_timeout_s = 0.5;
  UgvModel model(p, floor, 0.0, 0.0, 0.0, 0.0);
  CHECK(model.state().stopped_by_command);  // no setpoint yet
  model.command({1.0, 0.0, false, 0.0});
  double top_speed = 0.0;
  for (int i = 0; i < 300; ++i) {
    model.step(kDt);
    const double t = model.state().t_s;
    if (t < 0.5 - 1e-6) {
      CHECK_FALSE(model.state().stopped_by_command);
      top_speed = model.state().wheel_speed_mps;
    } else if (t > 0.5 + 1e-6) {
      CHECK(model.state().stopped_by_command);
    }
  }
  CHECK(top_speed == Approx(0.245).margin(1e-9));  // 0.49 s at 0.5 m/s^2
  CHECK(model.state().wheel_speed_mps == 0.0);
}

TEST_CASE("the body stops at a wall with one collision event", "[sim_ugv]") {
  FakeTerrain floor;
  floor.wall_x_m = 5.0;
  UgvModel model(UgvModelParams{}, floor, 0.0, 0.0, 0.0, 0.0);
  // The spheres reach the front of the 1.2 m body.
  double front = -1e9;
  for (const Eigen::Vector4d& s : model.body_spheres()) front = std::max(front, s.x() + s.w());
  CHECK(front == Approx(0.6));
  std::vector<UgvCollision> collisions;
  double farthest = -1e9;
  for (int i = 0; i < 1500; ++i) {
    model.command({1.0, 0.0, false, model.state().t_s});
    if (auto c = model.step(kDt)) collisions.push_back(*c);
    farthest = std::max(farthest, model.state().x_m + front);
  }
  REQUIRE(collisions.size() == 1);
  CHECK(collisions[0].what == "wall");
  CHECK(collisions[0].point.x() == 5.0);
  CHECK(collisions[0].penetration_m > 0.0);
  CHECK(collisions[0].penetration_m < 0.02);
  // Pushing on, it creeps up to the wall (each refused move stalls the wheels)
  // but never into it.
  CHECK(farthest <= 5.0);
  CHECK(model.state().x_m + front > 5.0 - 0.01);
  CHECK(model.state().wheel_speed_mps < 0.2);
  // Backing away is allowed.
  const double stopped_x = model.state().x_m;
  for (int i = 0; i < 200; ++i) {
    model.command({-0.5, 0.0, false, model.state().t_s});
    CHECK_FALSE(model.step(kDt));
  }
  CHECK(model.state().x_m < stopped_x - 0.3);
  // Driving into it again is a new collision.
  int again = 0;
  for (int i = 0; i < 500; ++i) {
    model.command({1.0, 0.0, false, model.state().t_s});
    if (model.step(kDt)) ++again;
  }
  CHECK(again == 1);
}

TEST_CASE("the same seed gives the same run, another seed another", "[sim_ugv]") {
  FakeTerrain wet;
  wet.water_from_x_m = 1.0;
  wet.water_to_x_m = 50.0;
  wet.water_slip = 0.4;
  auto run = [&wet](uint64_t seed) {
    UgvModelParams p;
    p.seed = seed;
    UgvModel model(p, wet, 0.0, 0.0, 0.0, 0.0);
    drive(model, 1.0, 0.05, 20.0);
    return Eigen::Vector3d(model.state().x_m, model.state().y_m, model.state().yaw_rad);
  };
  CHECK(run(7) == run(7));
  CHECK(run(7) != run(8));
}

}  // namespace
}  // namespace flisp::sim::test

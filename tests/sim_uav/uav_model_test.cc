// UavModel against a fake world: the first-order response, the limits, the
// hover after the setpoint timeout, body and world frames, crashes.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

#include "components/sim_uav/uav_model.h"

namespace flisp::sim {
namespace {

// An empty world: nothing to touch.
std::optional<Contact> nothing(const Eigen::Vector3d&, double, double) { return std::nullopt; }

// Limits far out of the way, for the response's own shape.
UavModelParams unlimited() {
  UavModelParams p;
  p.limits.horizontal_speed_mps = 100.0;
  p.limits.up_speed_mps = 100.0;
  p.limits.down_speed_mps = 100.0;
  p.limits.horizontal_accel_mps2 = 1000.0;
  p.limits.vertical_accel_mps2 = 1000.0;
  p.limits.yaw_rate_radps = 100.0;
  return p;
}

UavSetpoint world_velocity(double vx, double vy, double vz, double yaw_rate = 0.0) {
  UavSetpoint s;
  s.frame = UavSetpoint::Frame::kWorld;
  s.linear = {vx, vy, vz};
  s.yaw_rate_radps = yaw_rate;
  return s;
}

// Runs the model at 100 Hz for `duration_s` from `t_s`, re-sending `setpoint`
// every step (as a planner at 100 Hz would); returns the end time.
double fly(UavModel& uav, const UavSetpoint& setpoint, double t_s, double duration_s) {
  const double dt = 0.01;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  for (int i = 0; i < steps; ++i) {
    uav.command(setpoint, t_s);
    t_s += dt;
    uav.step(dt, t_s);
  }
  return t_s;
}

TEST_CASE("a velocity step reaches 63 % of its size after one time constant", "[sim_uav]") {
  UavModelParams p = unlimited();
  p.tau_s = 0.3;
  UavModel uav(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  fly(uav, world_velocity(2.0, 0.0, 0.0), 0.0, 0.3);
  CHECK(uav.state().velocity.x() == Approx(2.0 * (1.0 - std::exp(-1.0))).margin(1e-6));
  fly(uav, world_velocity(2.0, 0.0, 0.0), 0.3, 0.6);  // 3 tau: 95 %
  CHECK(uav.state().velocity.x() == Approx(2.0 * (1.0 - std::exp(-3.0))).margin(1e-6));
  // The position is the integral of the response: v (t - tau (1 - e^{-t/tau})).
  const double t = 0.9;
  CHECK(uav.state().position.x() ==
        Approx(2.0 * (t - 0.3 * (1.0 - std::exp(-t / 0.3)))).margin(1e-4));
  CHECK(uav.state().position.z() == Approx(3.0).margin(1e-12));
}

TEST_CASE("the step size does not change the response (position to second order)", "[sim_uav]") {
  UavModelParams p = unlimited();
  UavModel fine(p, Eigen::Vector3d::Zero(), 0.0, nothing);
  UavModel coarse(p, Eigen::Vector3d::Zero(), 0.0, nothing);
  fine.command(world_velocity(1.0, 0.0, 0.0), 0.0);
  coarse.command(world_velocity(1.0, 0.0, 0.0), 0.0);
  for (int i = 1; i <= 50; ++i) fine.step(0.001, i * 0.001);
  coarse.step(0.05, 0.05);  // substeps of at most max_substep_s inside
  CHECK(coarse.state().velocity.x() == Approx(fine.state().velocity.x()).margin(1e-9));
  CHECK(coarse.state().position.x() == Approx(fine.state().position.x()).margin(1e-5));
}

TEST_CASE("acceleration limits bound the change of velocity", "[sim_uav]") {
  UavModelParams p;  // PX4-like defaults: 3 m/s^2 horizontal and vertical
  UavModel uav(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  fly(uav, world_velocity(3.0, 4.0, 0.0), 0.0, 0.5);
  // 5 m/s asked; the first-order response would want 16 m/s^2, the limit allows 3.
  CHECK(uav.state().velocity.head<2>().norm() == Approx(1.5).margin(1e-6));
  CHECK(uav.state().velocity.y() / uav.state().velocity.x() == Approx(4.0 / 3.0));
  UavModel climb(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  fly(climb, world_velocity(0.0, 0.0, 3.0), 0.0, 0.2);
  CHECK(climb.state().velocity.z() == Approx(0.6).margin(1e-6));
}

TEST_CASE("speed limits clamp the setpoint: horizontal, up and down", "[sim_uav]") {
  UavModelParams p;
  p.limits.horizontal_speed_mps = 2.0;
  p.limits.up_speed_mps = 1.0;
  p.limits.down_speed_mps = 0.5;
  UavModel uav(p, Eigen::Vector3d(0, 0, 50), 0.0, nothing);
  fly(uav, world_velocity(10.0, 10.0, 5.0), 0.0, 10.0);
  CHECK(uav.state().velocity.head<2>().norm() == Approx(2.0).margin(1e-6));
  CHECK(uav.state().velocity.x() == Approx(uav.state().velocity.y()));
  CHECK(uav.state().velocity.z() == Approx(1.0).margin(1e-6));
  fly(uav, world_velocity(0.0, 0.0, -5.0), 10.0, 10.0);
  CHECK(uav.state().velocity.z() == Approx(-0.5).margin(1e-6));
}

TEST_CASE("without setpoints for hover_timeout_s the UAV brakes and holds its position",
          "[sim_uav]") {
  UavModelParams p;
  UavModel uav(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  double t = fly(uav, world_velocity(2.0, 0.0, 0.0), 0.0, 3.0);
  REQUIRE(uav.state().velocity.x() == Approx(2.0).margin(0.01));
  // The last setpoint is still followed for the timeout...
  for (int i = 0; i < 99; ++i) uav.step(0.01, t += 0.01);
  CHECK_FALSE(uav.hovering());
  CHECK(uav.state().velocity.x() == Approx(2.0).margin(0.01));
  // ...then the UAV brakes within its acceleration limit and stays.
  for (int i = 0; i < 2; ++i) uav.step(0.01, t += 0.01);
  CHECK(uav.hovering());
  const double braking_from = uav.state().position.x();
  for (int i = 0; i < 500; ++i) uav.step(0.01, t += 0.01);
  CHECK(uav.state().velocity.norm() < 1e-3);
  const Eigen::Vector3d held = uav.state().position;
  for (int i = 0; i < 500; ++i) uav.step(0.01, t += 0.01);
  CHECK((uav.state().position - held).norm() < 1e-3);
  // Braking from 2 m/s at <= 3 m/s^2 takes at least 2^2 / (2 * 3) = 0.67 m.
  CHECK(held.x() - braking_from > 0.66);
  CHECK(held.x() - braking_from < 1.0);
}

TEST_CASE("a hold setpoint brakes the UAV at once, before any timeout", "[sim_uav]") {
  UavModel uav(UavModelParams{}, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  double t = fly(uav, world_velocity(0.0, 1.0, 0.0), 0.0, 2.0);
  UavSetpoint hold;
  hold.hold = true;
  hold.linear = {5.0, 5.0, 5.0};  // ignored
  t = fly(uav, hold, t, 0.01);
  CHECK(uav.hovering());
  t = fly(uav, hold, t, 1.5);
  CHECK(uav.state().velocity.norm() < 0.05);
  const double y = uav.state().position.y();
  fly(uav, hold, t, 5.0);
  CHECK(uav.state().velocity.norm() < 1e-3);
  CHECK(uav.state().position.y() == Approx(y).margin(0.05));  // held where it stopped
}

TEST_CASE("the UAV hovers until its first setpoint", "[sim_uav]") {
  UavModel uav(UavModelParams{}, Eigen::Vector3d(1, 2, 3), 0.5, nothing);
  for (int i = 1; i <= 100; ++i) uav.step(0.01, i * 0.01);
  CHECK(uav.hovering());
  CHECK((uav.state().position - Eigen::Vector3d(1, 2, 3)).norm() < 1e-12);
  CHECK(uav.state().yaw_rad == Approx(0.5));
}

TEST_CASE("body-frame setpoints turn with the yaw; world-frame ones do not", "[sim_uav]") {
  UavModelParams p = unlimited();
  const double yaw = M_PI / 2;  // facing world +y
  UavSetpoint body;
  body.frame = UavSetpoint::Frame::kBody;
  body.linear = {1.0, 0.0, 0.5};  // forward and up
  UavModel a(p, Eigen::Vector3d::Zero(), yaw, nothing);
  fly(a, body, 0.0, 5.0);
  CHECK(a.state().velocity.x() == Approx(0.0).margin(1e-6));
  CHECK(a.state().velocity.y() == Approx(1.0).margin(1e-6));
  CHECK(a.state().velocity.z() == Approx(0.5).margin(1e-6));
  UavModel b(p, Eigen::Vector3d::Zero(), yaw, nothing);
  fly(b, world_velocity(1.0, 0.0, 0.5), 0.0, 5.0);
  CHECK(b.state().velocity.x() == Approx(1.0).margin(1e-6));
  CHECK(b.state().velocity.y() == Approx(0.0).margin(1e-6));
}

TEST_CASE("yaw rate follows the setpoint within its limit and turns body velocities",
          "[sim_uav]") {
  UavModelParams p;
  p.limits.yaw_rate_radps = 0.5;
  UavModel uav(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  fly(uav, world_velocity(0, 0, 0, 2.0), 0.0, 3.0);
  CHECK(uav.state().yaw_rate_radps == Approx(0.5).margin(1e-3));
  // Integral of 0.5 (1 - e^{-t/0.3}) over 3 s.
  CHECK(uav.state().yaw_rad == Approx(0.5 * (3.0 - 0.3 * (1.0 - std::exp(-10.0)))).margin(1e-3));
}

TEST_CASE("the attitude tilts with the acceleration and is level in hover", "[sim_uav]") {
  UavModel uav(UavModelParams{}, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
  const Eigen::Vector3d up = uav.orientation() * Eigen::Vector3d::UnitZ();
  CHECK(up.z() == Approx(1.0));
  fly(uav, world_velocity(5.0, 0.0, 0.0), 0.0, 0.1);  // accelerating at 3 m/s^2 along +x
  const Eigen::Vector3d thrust = uav.orientation() * Eigen::Vector3d::UnitZ();
  CHECK(std::atan2(thrust.x(), thrust.z()) == Approx(std::atan2(3.0, 9.81)).margin(1e-3));
  const Eigen::Vector3d forward = uav.orientation() * Eigen::Vector3d::UnitX();
  CHECK(forward.y() == Approx(0.0).margin(1e-9));
}

TEST_CASE("a contact crashes the UAV: reported once, then it stays", "[sim_uav]") {
  // A wall at x = 5.
  int queries = 0;
  auto wall = [&queries](const Eigen::Vector3d& c, double r, double) -> std::optional<Contact> {
    ++queries;
    if (c.x() + r < 5.0) return std::nullopt;
    return Contact{"wall", Eigen::Vector3d(5.0, c.y(), c.z()), c.x() + r - 5.0};
  };
  UavModel uav(UavModelParams{}, Eigen::Vector3d(0, 0, 3), 0.0, wall);
  int reports = 0;
  std::optional<Contact> first;
  double t = 0.0;
  for (int i = 0; i < 1000; ++i) {
    uav.command(world_velocity(2.0, 0.0, 0.0), t);
    t += 0.01;
    if (auto c = uav.step(0.01, t)) {
      ++reports;
      first = c;
    }
  }
  CHECK(queries == 1000);
  REQUIRE(reports == 1);
  CHECK(first->what == "wall");
  CHECK(first->penetration_m < 0.03);  // found within a step at 2 m/s
  CHECK(uav.state().crashed);
  CHECK(uav.state().velocity.norm() == 0.0);
  CHECK(uav.state().position.x() == Approx(5.0 - 0.35).margin(0.03));
}

TEST_CASE("a crashed UAV reports each new contact episode once", "[sim_uav]") {
  // A person walks through the hovering UAV twice: contact during [1, 2) and [3, 4) s.
  auto person = [](const Eigen::Vector3d& c, double, double t) -> std::optional<Contact> {
    if ((t >= 1.0 && t < 2.0) || (t >= 3.0 && t < 4.0)) return Contact{"person bob", c, 0.1};
    return std::nullopt;
  };
  UavModel uav(UavModelParams{}, Eigen::Vector3d(0, 0, 1), 0.0, person);
  std::vector<double> reports;
  for (int i = 1; i <= 500; ++i) {
    if (auto c = uav.step(0.01, i * 0.01)) {
      CHECK(c->what == "person bob");
      reports.push_back(i * 0.01);
    }
  }
  REQUIRE(reports.size() == 2);
  CHECK(reports[0] == Approx(1.0));
  CHECK(reports[1] == Approx(3.0));
}

TEST_CASE("gusts move a hovering UAV a little, the same way for the same seed", "[sim_uav]") {
  UavModelParams p;
  p.disturbance_mps2 = 0.3;
  auto run = [&p](uint64_t seed) {
    p.seed = seed;
    UavModel uav(p, Eigen::Vector3d(0, 0, 3), 0.0, nothing);
    double drift = 0.0;
    for (int i = 1; i <= 3000; ++i) {
      uav.step(0.01, i * 0.01);
      drift = std::max(drift, (uav.state().position - Eigen::Vector3d(0, 0, 3)).norm());
    }
    return std::make_pair(uav.state().position, drift);
  };
  const auto a = run(7);
  const auto b = run(7);
  const auto c = run(8);
  CHECK(a.first == b.first);
  CHECK(a.first != c.first);
  CHECK(a.second > 0.001);
  CHECK(a.second < 0.5);  // the position hold pulls it back
}

}  // namespace
}  // namespace flisp::sim

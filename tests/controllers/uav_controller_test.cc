// The UAV's feed-forward PD controller closing the loop around the simulated
// quadrotor (first-order velocity response, acceleration limits).
#include <catch2/catch.hpp>

#include <cmath>

#include "components/controllers/angles.h"
#include "components/controllers/uav_pd_controller.h"
#include "components/sim_uav/uav_model.h"
#include "components/trajectory/bspline_trajectory.h"

namespace flisp::control {
namespace {

using trajectory::TrajectoryState;

// Along x at 3 m, then a climbing left arc.
std::vector<Eigen::Vector3d> uav_path() {
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 5; ++i) path.emplace_back(2.0 * i, 0, 3);
  for (int i = 1; i <= 15; ++i) {
    const double a = (M_PI / 2) * i / 15;
    path.emplace_back(10 + 12 * std::sin(a), 12 - 12 * std::cos(a), 3 + 0.1 * i);
  }
  return path;
}

TEST_CASE("UAV PD follows a B-spline trajectory with the simulated quadrotor", "[uav_controller]") {
  trajectory::BSplineOptions options;
  options.limits = {2.0, 1.5};
  TrajectoryState start;
  start.position = {0, 0, 3};
  const trajectory::BSplineTrajectory traj(start, uav_path(), options);
  REQUIRE(traj.within_limits());
  sim::UavModelParams model_params;
  sim::UavModel model(model_params, start.position, 0.0,
                      [](const Eigen::Vector3d&, double, double) { return std::optional<sim::Contact>{}; });
  UavControllerParams params;
  double worst = 0.0;
  double t = 0.0;
  for (int k = 0; t < traj.duration_s() + 3.0; ++k) {
    t = k * 0.01;
    const sim::UavState& s = model.state();
    if (k % 5 == 0) {
      const UavCommand c = uav_command(traj.sample(t), {s.position, s.velocity, s.yaw_rad}, params);
      sim::UavSetpoint setpoint;
      setpoint.linear = c.linear;
      setpoint.yaw_rate_radps = c.yaw_rate_rps;
      model.command(setpoint, t);
      worst = std::max(worst, c.position_error_m);
    }
    model.step(0.01, t + 0.01);
  }
  INFO("worst tracking error " << worst);
  CHECK(worst < 0.3);
  CHECK((model.state().position - uav_path().back()).norm() < 0.1);
  // Yaw follows the direction of flight: about +90 degrees after the arc.
  CHECK(std::abs(wrap_angle(model.state().yaw_rad - traj.sample(traj.duration_s()).yaw_rad)) < 0.1);
}

TEST_CASE("UAV PD saturates horizontally by norm, vertically per direction", "[uav_controller]") {
  UavControllerParams params;
  TrajectoryState ref;
  ref.position = {30, 40, -20};
  const UavCommand c = uav_command(ref, UavState{}, params);
  CHECK(c.saturated);
  CHECK(c.linear.head<2>().norm() == Approx(params.max_horizontal_speed_mps));
  CHECK(c.linear.y() / c.linear.x() == Approx(40.0 / 30.0));  // direction kept
  CHECK(c.linear.z() == Approx(-params.max_down_speed_mps));
  ref.position = {0, 0, 0.2};
  ref.velocity = {0.5, 0, 0};
  const UavCommand small = uav_command(ref, UavState{}, params);
  CHECK_FALSE(small.saturated);
  // v_ff + Kp e + Kd (v_ref - v)
  CHECK(small.linear.x() == Approx(0.5 + params.kd * 0.5));
  CHECK(small.linear.z() == Approx(params.kp * 0.2));
}

}  // namespace
}  // namespace flisp::control

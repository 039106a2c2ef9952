// The UGV's feed-forward PD controller closing the loop around the simulator's
// vehicle model (slow steering lag, acceleration limits) on a flat floor.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "components/controllers/ugv_pd_controller.h"
#include "components/sim_ugv/ugv_model.h"
#include "components/trajectory/cruise_trajectory.h"
#include "components/trajectory/minimum_jerk_trajectory.h"
#include "tests/sim_ugv/fake_terrain.h"

namespace flisp::control {
namespace {

using trajectory::Trajectory;
using trajectory::TrajectoryState;

std::vector<Eigen::Vector3d> straight_path() {
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 10; ++i) path.emplace_back(2.0 * i, 0.0, 0.0);
  return path;
}

// 5 m straight, then a 20 m-radius arc to the left through 60 degrees.
std::vector<Eigen::Vector3d> arc_path() {
  std::vector<Eigen::Vector3d> path{{2.5, 0, 0}, {5, 0, 0}};
  for (int i = 1; i <= 20; ++i) {
    const double a = (M_PI / 3) * i / 20;
    path.emplace_back(5 + 20 * std::sin(a), 20 - 20 * std::cos(a), 0);
  }
  return path;
}

// Distance from p to the polyline traced by the trajectory.
double distance_to(const Trajectory& traj, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (double t = 0.0; t <= traj.duration_s(); t += 0.02) {
    best = std::min(best, (traj.sample(t).position.head<2>() - p).norm());
  }
  return best;
}

struct Run {
  double max_lateral_m = 0.0;
  double final_error_m = 0.0;
  bool saturated = false;
};

// 100 Hz model, 20 Hz controller, starting on the path's start at rest.
Run follow(const Trajectory& traj, const UgvControllerParams& params, double start_y = 0.0) {
  sim::test::FakeTerrain floor;
  sim::UgvModelParams model_params;
  model_params.command_timeout_s = 1.0;
  sim::UgvModel model(model_params, floor, 0.0, start_y, 0.0, 0.0);
  Run run;
  const double end_t = traj.duration_s() + 5.0;
  for (int k = 0; k * 0.01 < end_t; ++k) {
    const double t = k * 0.01;
    const sim::UgvState& s = model.state();
    if (k % 5 == 0) {
      UgvState state{s.x_m, s.y_m, s.yaw_rad, s.wheel_speed_mps, s.yaw_rate_rps};
      const UgvCommand command = ugv_command(traj.sample(t), state, params);
      run.saturated = run.saturated || command.saturated;
      model.command({command.forward_mps, command.yaw_rate_rps, false, t});
    }
    model.step(0.01);
    if (t > 2.0) run.max_lateral_m = std::max(run.max_lateral_m, distance_to(traj, {s.x_m, s.y_m}));
  }
  const TrajectoryState end = traj.sample(traj.duration_s());
  run.final_error_m = (end.position.head<2>() - Eigen::Vector2d(model.state().x_m, model.state().y_m)).norm();
  return run;
}

UgvControllerParams vehicle_limits() {
  UgvControllerParams params;
  params.max_speed_mps = 1.2;
  params.max_yaw_rate_rps = 0.5;
  return params;
}

TEST_CASE("UGV PD follows a minimum-jerk trajectory on a straight and an arc", "[ugv_controller]") {
  trajectory::MinimumJerkOptions options;
  options.limits = {1.0, 0.4};
  SECTION("straight") {
    const trajectory::MinimumJerkTrajectory traj(TrajectoryState{}, straight_path(), options);
    const Run run = follow(traj, vehicle_limits());
    INFO("lateral " << run.max_lateral_m << " final " << run.final_error_m);
    CHECK(run.max_lateral_m < 0.05);
    CHECK(run.final_error_m < 0.1);
  }
  SECTION("arc") {
    const trajectory::MinimumJerkTrajectory traj(TrajectoryState{}, arc_path(), options);
    const Run run = follow(traj, vehicle_limits());
    INFO("lateral " << run.max_lateral_m << " final " << run.final_error_m);
    CHECK(run.max_lateral_m < 0.15);
    CHECK(run.final_error_m < 0.15);
  }
}

TEST_CASE("UGV PD recovers from a lateral offset and follows a cruise on the arc",
          "[ugv_controller]") {
  trajectory::CruiseOptions options;
  options.speed_mps = 0.8;
  options.limits = {1.0, 0.3};
  options.max_yaw_rate_rps = 0.4;
  const trajectory::CruiseTrajectory traj(TrajectoryState{}, arc_path(), options);
  const Run on = follow(traj, vehicle_limits());
  INFO("on path: lateral " << on.max_lateral_m << " final " << on.final_error_m);
  CHECK(on.max_lateral_m < 0.15);
  CHECK(on.final_error_m < 0.15);
  // Starting 0.5 m to the side: the error decays, the end is reached as closely.
  const Run off = follow(traj, vehicle_limits(), 0.5);
  INFO("offset start: final " << off.final_error_m);
  CHECK(off.final_error_m < 0.15);
}

TEST_CASE("UGV PD saturates to the vehicle's limits", "[ugv_controller]") {
  UgvControllerParams params = vehicle_limits();
  TrajectoryState far;
  far.position = {10, 10, 0};
  far.velocity = {1, 1, 0};
  far.yaw_rad = M_PI / 4;
  far.yaw_rate_rps = 0.3;
  const UgvCommand c = ugv_command(far, UgvState{}, params);
  CHECK(c.saturated);
  CHECK(c.forward_mps == params.max_speed_mps);
  CHECK(c.yaw_rate_rps == params.max_yaw_rate_rps);
  CHECK(c.cross_error_m == Approx(10.0));
  CHECK(c.heading_error_rad == Approx(M_PI / 4));
  // Behind the vehicle: no reversing when max_reverse_speed_mps is 0.
  TrajectoryState behind;
  behind.position = {-3, 0, 0};
  CHECK(ugv_command(behind, UgvState{}, params).forward_mps == 0.0);
  params.max_reverse_speed_mps = 0.3;
  CHECK(ugv_command(behind, UgvState{}, params).forward_mps == Approx(-0.3));
  // On the reference with its velocity: the feed-forward alone, unsaturated.
  TrajectoryState on;
  on.velocity = {0.5, 0, 0};
  on.yaw_rate_rps = 0.1;
  const UgvCommand ff = ugv_command(on, UgvState{0, 0, 0, 0.5, 0.1}, params);
  CHECK_FALSE(ff.saturated);
  CHECK(ff.forward_mps == Approx(0.5));
  CHECK(ff.yaw_rate_rps == Approx(0.1));
}

TEST_CASE("wrap_angle maps to (-pi, pi]", "[ugv_controller]") {
  CHECK(wrap_angle(3 * M_PI) == Approx(M_PI));
  CHECK(wrap_angle(-M_PI) == Approx(M_PI));
  CHECK(wrap_angle(0.5 - 4 * M_PI) == Approx(0.5));
}

}  // namespace
}  // namespace flisp::control

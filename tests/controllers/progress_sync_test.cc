// The rate that keeps the UAV's reference level with the UGV
// (components/controllers/progress_sync.h): its shape, the trajectory limits,
// the scaled reference, and the governed reference on a B-spline against a
// UGV driving faster or slower than the spline's own timing.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "components/controllers/path_progress.h"
#include "components/controllers/progress_sync.h"
#include "components/trajectory/bspline_trajectory.h"

namespace flisp::control {
namespace {

using trajectory::TrajectoryState;

TEST_CASE("the rate is 1 at the target lead, 0 a window ahead, the catch-up rate a window behind",
          "[progress_sync]") {
  ProgressSyncParams params;  // window 1 m, target 0, catch-up 2
  CHECK(progress_rate(0.0, params) == 1.0);
  CHECK(progress_rate(1.0, params) == 0.0);
  CHECK(progress_rate(7.0, params) == 0.0);
  CHECK(progress_rate(-1.0, params) == Approx(2.0));
  CHECK(progress_rate(-30.0, params) == Approx(2.0));
  CHECK(progress_rate(0.5, params) == Approx(0.5));
  // Monotone (falling as the lead grows) and continuous across the window.
  double previous = progress_rate(-3.0, params);
  for (double lead = -3.0; lead <= 3.0; lead += 0.01) {
    const double r = progress_rate(lead, params);
    CHECK(r <= previous);
    CHECK(previous - r < 0.03);
    previous = r;
  }
}

TEST_CASE("without catching up the rate is 1 however far behind; the target lead shifts it",
          "[progress_sync]") {
  ProgressSyncParams params;
  params.catch_up_rate = 1.0;
  for (double lead : {0.0, -0.3, -1.0, -25.0}) CHECK(progress_rate(lead, params) == 1.0);
  CHECK(progress_rate(0.7, params) < 1.0);
  params.target_lead_m = 2.0;
  params.lead_window_m = 0.5;
  CHECK(progress_rate(2.0, params) == 1.0);
  CHECK(progress_rate(1.0, params) == 1.0);
  CHECK(progress_rate(2.25, params) == Approx(0.5));
  CHECK(progress_rate(2.5, params) == 0.0);
}

TEST_CASE("the rate is lowered to keep the spline's limits", "[progress_sync]") {
  const trajectory::Limits limits{2.0, 1.5};
  TrajectoryState state;
  state.velocity = {1.0, 0.0, 0.0};
  CHECK(rate_within_limits(1.5, state, limits) == 1.5);
  CHECK(rate_within_limits(3.0, state, limits) == Approx(2.0));  // r |v| <= 2 m/s
  state.acceleration = {0.0, 0.6, 0.0};
  CHECK(rate_within_limits(3.0, state, limits) == Approx(std::sqrt(1.5 / 0.6)));  // r^2 |a|
  CHECK(rate_within_limits(0.4, state, limits) == 0.4);
  CHECK(rate_within_limits(0.0, TrajectoryState{}, limits) == 0.0);
}

TEST_CASE("the reference passed at a rate: velocity r, acceleration r^2, same place and heading",
          "[progress_sync]") {
  TrajectoryState state;
  state.position = {1, 2, 3};
  state.velocity = {2, 0, 0.5};
  state.acceleration = {0, 1, 0};
  state.yaw_rad = 0.4;
  state.yaw_rate_rps = 0.2;
  const TrajectoryState half = at_rate(state, 0.5);
  CHECK(half.position == state.position);
  CHECK(half.velocity.isApprox(Eigen::Vector3d(1, 0, 0.25)));
  CHECK(half.acceleration.isApprox(Eigen::Vector3d(0, 0.25, 0)));
  CHECK(half.yaw_rad == 0.4);
  CHECK(half.yaw_rate_rps == Approx(0.1));
  const TrajectoryState stopped = at_rate(state, 0.0);
  CHECK(stopped.velocity.isZero());
  CHECK(stopped.yaw_rad == 0.4);  // still facing the way the path goes
}

// The reference on a B-spline along a 40 m path at 5 m, tau advanced at
// 20 Hz by the governed rate, while the UGV drives along x below at `ugv_mps`.
// Returns the lead of the reference over the UGV, smallest and largest after
// `settle_s`; `peak_mps` is the reference's largest speed.
struct Leads {
  double min_m = 1e9, max_m = -1e9, peak_mps = 0.0;
};
Leads governed(double ugv_mps, double settle_s, const ProgressSyncParams& params) {
  std::vector<Eigen::Vector3d> path;
  for (int i = 1; i <= 40; ++i) path.emplace_back(i, 0.0, 5.0);
  trajectory::BSplineOptions options;
  options.limits = {2.0, 1.5};
  TrajectoryState start;
  start.position = {0, 0, 5};
  const trajectory::BSplineTrajectory spline(start, path, options);
  const PathProgress progress(path);
  Leads leads;
  double tau = 0.0;
  const double dt = 0.05;
  for (double t = 0.0; t < 20.0; t += dt) {
    const Eigen::Vector3d ugv(ugv_mps * t, 0.3, 0.0);
    const TrajectoryState at_tau = spline.sample(tau);
    const double lead = progress.arc_length_of(at_tau.position) - progress.arc_length_of(ugv);
    const double r = rate_within_limits(progress_rate(lead, params), at_tau, options.limits);
    leads.peak_mps = std::max(leads.peak_mps, at_rate(at_tau, r).velocity.norm());
    if (t >= settle_s) {
      leads.min_m = std::min(leads.min_m, lead);
      leads.max_m = std::max(leads.max_m, lead);
    }
    tau += r * dt;
  }
  return leads;
}

TEST_CASE("governed, the reference keeps level with a UGV slower than the spline", "[progress_sync]") {
  // Timed by itself the spline is ahead of a 1 m/s UGV by metres after 20 s.
  const ProgressSyncParams params;
  const Leads leads = governed(1.0, 3.0, params);
  INFO("lead " << leads.min_m << " .. " << leads.max_m << " m");
  CHECK(leads.min_m > -0.2);
  CHECK(leads.max_m < params.lead_window_m);
  CHECK(leads.peak_mps <= 2.0 + 1e-9);
}

TEST_CASE("governed, the reference catches up with a UGV faster than the spline", "[progress_sync]") {
  // The spline's own timing (about 1.2 m/s on 1 m legs) falls behind 1.5 m/s.
  ProgressSyncParams params;
  const Leads leads = governed(1.5, 5.0, params);
  INFO("lead " << leads.min_m << " .. " << leads.max_m << " m");
  CHECK(leads.min_m > -params.lead_window_m);
  CHECK(leads.max_m < 0.2);
  CHECK(leads.peak_mps <= 2.0 + 1e-9);
  params.catch_up_rate = 1.0;  // no faster than its own timing: left behind
  CHECK(governed(1.5, 5.0, params).min_m < -3.0);
}

}  // namespace
}  // namespace flisp::control

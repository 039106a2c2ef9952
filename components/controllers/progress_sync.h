// Synchronising the UAV's reference with the UGV's progress. The paper's UAV
// path pairs each UAV waypoint with a UGV waypoint (P_lowest) and keeps it in
// the communication sphere around it (eq. 25): the UAV belongs over the UGV,
// wherever along the path the UGV is now. Timed by itself (eq. 40) the
// B-spline goes at its own speed, not the UGV's, so the reference is moved on
// by a governed clock instead: the spline's time tau grows by r dt per control
// tick, with the rate r from the reference's lead over the UGV along the path,
//
//     lead = s_ref - s_ugv - target_lead     (path_progress.h)
//     r = 1 - S(lead / W)                    lead >= 0: slower, 0 once W ahead
//     r = 1 + (r_catch - 1) S(-lead / W)     lead <  0: faster, to catch up
//
// S(u) = 3u^2 - 2u^3 on [0, 1] (smooth, monotone), W the window. Faster than
// the spline's own timing (r_catch > 1) is needed because the spline replanned
// every scan from the commanded state may itself be no faster than the UGV;
// rate_within_limits() keeps r v and r^2 a inside the spline's limits.
#pragma once

#include "components/trajectory/trajectory.h"

namespace flisp::control {

struct ProgressSyncParams {
  double lead_window_m = 1.0;    ///< W: r is 0 this far ahead of the target, r_catch this far behind
  double target_lead_m = 0.0;    ///< where the reference belongs, ahead of the UGV [m]
  double catch_up_rate = 2.0;    ///< r_catch >= 1; 1: never faster than the spline's own timing
};

/// r for the reference `lead_m` ahead of the UGV (before target_lead_m is taken off).
double progress_rate(double lead_m, const ProgressSyncParams& params);

/// `rate` lowered so that the reference moved at it from the spline's `state`
/// keeps `limits`: rate |v| <= max_speed, rate^2 |a| <= max_accel (>= 0).
double rate_within_limits(double rate, const trajectory::TrajectoryState& state,
                          const trajectory::Limits& limits);

/// The reference when the spline's `state` is passed at `rate`: velocity and
/// yaw rate times r, acceleration times r^2 (the term in dr/dt is left out:
/// r changes slowly); position and yaw unchanged.
trajectory::TrajectoryState at_rate(const trajectory::TrajectoryState& state, double rate);

}  // namespace flisp::control

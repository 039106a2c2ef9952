// Stage 9 of the FLISP UGV planner (paper section IV-A-4, "Final Path Smoothing and
// Pose Correction", eq. 21-24): the path leaves the vehicle turned part of the way
// towards the vehicle's own heading and roll, and blends into the exact path.
//
// Frames. Stages 2-6 work in the tunnel-aligned frame (x along the tunnel, z up,
// origin at the LiDAR; attitude_estimation.h). q_d of eq. (2) maps LiDAR to aligned
// coordinates, q_d = q_z(yaw) q_y(pitch) q_x(roll), so the exact path in the LiDAR
// frame is q_d^-1 p. A LiDAR turned left of the tunnel by yaw sees that path heading
// off at -yaw: following it exactly means turning by the whole yaw at once, on a
// curved floor (rollover risk, the paper's motivation).
//
// What eq. (21)-(24) mean here.
//  - p_local(i): path point i in the aligned frame (the planner's output so far).
//  - p_global(i): the same point in the LiDAR frame (x forward, y left, z up), the
//    executable path.
//  - q_0 (eq. 24, i >= n_transition): the exact transform q_d^-1, so far points are
//    exactly where the planner put them.
//  - q_theta(i) (i < n_transition): q_d^-1 with the yaw and the roll of eq. (2) each
//    reduced by the interpolated adjusted angle of eq. (23),
//        q_theta(i) = [q_z(yaw - psi_i) q_y(pitch) q_x(roll - phi_i)]^-1
//                   = q_x(phi_i) q_d^-1 q_z(psi_i),
//    psi_i = f_yaw yaw (1 - i/n_t), phi_i = f_roll roll (1 - i/n_t): the near path is
//    mapped as if the vehicle were less turned and less rolled, i.e. it is turned
//    towards the vehicle's axes by psi_i about the vertical (aligned z) and by phi_i
//    about the LiDAR's x axis. The paper's q_0 is q_theta at zero angles, so the
//    transform is continuous in the angles; at i = n_t eq. (23) gives zero and the two
//    branches of eq. (24) agree exactly (n_t is a whole number of points, below).
//    In the paper's own words: rotate the path by theta(i) in the tunnel frame, then
//    map it into the vehicle frame; we write the second step out.
//  - theta_yaw in eq. (22) is the adjusted yaw f_yaw * yaw: eq. (21) is applied "first",
//    eq. (23) needs the adjusted angles, and eq. (22)-(23) use one symbol theta_yaw; the
//    prototype did the same ("abs(adjusted yaw)").
//
// Rotation centre: path point 0, not the vehicle origin. Rotating point i by psi_i
// moves it by psi_i |p_i - c| across the path. About the LiDAR origin, c = 0, even
// the first point moves (psi_0 |p_0|: 0.15 m for a point 1.5 m ahead at psi = 0.1 rad,
// 0.34 m when the vehicle is 3 m off the axis, mostly along the tunnel), and the roll
// turns the floor, h = 1.2 m below the sensor, sideways by phi h. About p_0 the start
// of the path stays on the floor where the planner put it and the correction is purely
// a change of the path's initial direction, blended out. The roll part then only tilts
// the near path about the LiDAR's x axis through p_0: points beside that axis (the path
// runs at -yaw to it, or bends) rise or sink by phi_i times their distance from it, at
// most f_roll |roll| L |sin yaw| / 4 (4 cm for roll 0.2, yaw 0.35 rad, L = 25 m); a
// path straight ahead of the LiDAR is not moved by it at all. The far points
// move the same either way: the lateral offset from the exact path is
// psi_0 (1 - s/L) s at arc length s from p_0 over a transition of length L, the
// largest psi_0 L / 4 at s = L / 2 (0.65 m for yaw 0.35 rad, f_yaw 0.3, L = 25 m),
// zero again at L; a constant angle instead of eq. (23)'s ramp would swing a point
// 50 m ahead by 50 psi_0 (5 m at 0.1 rad), into the wall.
//
// Consequences worth knowing (all follow from the paper's linear ramp):
//  - The first segment (p_0 to p_1) turns by psi_1 = f_yaw yaw (1 - 1/n_t), not quite
//    f_yaw yaw: p_0 is the centre, so p_1 carries the first non-trivial angle.
//  - Position is continuous at n_t but the heading is not: the ramp brings the path
//    back onto the exact one at an angle of about f_yaw |yaw| (0.1 rad for yaw
//    0.35 rad), a kink at point n_t.
//  - Consecutive points: |p'_{i+1} - p'_i| <= |p_{i+1} - p_i| + (|dpsi| + |dphi|)
//    |p_i - p_0| with dpsi = f_yaw yaw / n_t, i.e. at most a fraction
//    (f_yaw |yaw| + f_roll |roll|) of a step longer or shorter than before.
//  - The yaw turn is about the vertical, so heights are kept; on a curved floor a point
//    moved sideways by d leaves it by about d^2 / (2 R) (3 cm for d = 0.65 m, R = 6.5 m).
//  - n_t counts points, so run this on the evenly spaced path, before pruning
//    (path_pruning.h): a straight path pruned to 2 points has n_t = 1, no correction.
//    The obstacle check of stage 7 saw the uncorrected path; the correction moves it
//    by the offset above.
//
// @see paper section IV-A-4; docs/ugv_planner.md; attitude_estimation.h (eq. 2).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flisp::ugv {

/// shared/reference/flisp-parameters.md, row "pose (eq. 21-24)".
struct PoseCorrectionParams {
  /// f_shrink of eq. (21) for the yaw (prototype 0.3): the fraction of the measured
  /// yaw the path start is turned towards the vehicle's heading. 0: exact transform.
  double yaw_shrink = 0.3;
  /// f_shrink of eq. (21) for the roll (prototype 0.1).
  double roll_shrink = 0.1;
  /// The same for the vehicle's lateral offset from the path's start (vehicle_entry.h):
  /// the fraction of it by which the path's start is moved onto the vehicle. Not in
  /// the paper, whose path starts on the centreline beside an off-centre vehicle
  /// (after passing a person: 1.3 m to its side, where a non-holonomic vehicle can
  /// only turn towards it on the spot). 0: the paper's.
  double lateral_shrink = 1.0;
  /// The entry's steepest heading against the path (its length is 1.5 times the
  /// offset over the tangent of this).
  double entry_max_heading_rad = 0.2;

  /// "" when usable, else the first problem naming the field, its value and the allowed
  /// range, e.g. "pose_correction.yaw_shrink = 2 is outside [0, 1]". NaN never passes.
  std::string validate() const;
};

/// Eq. (22): n_transition = min(n_total, n_total / (1 + exp(-|adjusted_yaw_rad|))),
/// rounded down to whole points and at least 1 (0 for an empty path). The logistic
/// factor lies in [0.5, 1), so the min never binds: the transition covers at least
/// half the points, even at zero yaw (where only the roll is blended).
std::size_t transition_point_count(std::size_t n_total, double adjusted_yaw_rad);

/// Eq. (23): adjusted_rad * (1 - i / n_transition) for i < n_transition, else 0.
/// Precondition: n_transition >= 1.
double transition_angle_rad(double adjusted_rad, std::size_t i, std::size_t n_transition);

/// Eq. (24)'s q_theta: q_x(roll_residual_rad) * q_d^-1 * q_z(yaw_residual_rad), the
/// rotation from aligned to LiDAR coordinates of the attitude
/// q_z(yaw - yaw_residual) q_y(pitch) q_x(roll - roll_residual). Zero residuals give
/// q_0 = q_d^-1. Precondition: aligned_from_lidar is a unit quaternion.
Eigen::Quaterniond corrected_lidar_from_aligned(const Eigen::Quaterniond& aligned_from_lidar,
                                                double yaw_residual_rad, double roll_residual_rad);

struct PoseCorrection {
  bool valid = false;
  std::string reason;  ///< why not valid, naming the value; "" when valid
  /// The corrected path, LiDAR frame (x forward, y left, z up), metres, one point per
  /// input point, in order. Empty when not valid.
  std::vector<Eigen::Vector3d> path_m;
  std::size_t transition_points = 0;  ///< n_transition, eq. (22)
  double yaw_adjusted_rad = 0.0;      ///< eq. (21), f_yaw * yaw
  double roll_adjusted_rad = 0.0;     ///< eq. (21), f_roll * roll
};

/// Stage 9, eq. (21)-(24): the path in the aligned frame (path_aligned_m, on the floor,
/// near to far, as stage 6 gives it) to the executable path in the LiDAR frame:
///   p'_i = q_d^-1 p_i                                      for i >= n_transition,
///   p'_i = q_d^-1 p_0 + q_theta(i) (p_i - p_0)             for i <  n_transition,
/// with q_theta(i) = corrected_lidar_from_aligned(q_d, psi_i, phi_i) and psi_i, phi_i
/// from eq. (21)-(23). Point 0 is exactly q_d^-1 p_0; points from n_transition on are
/// exactly the stage-1 transform.
///
/// roll_rad and yaw_rad must be the angles q_d was built from (eq. 2:
/// q_d = q_z(yaw) q_y(pitch) q_x(roll), fuse_yaw()); pitch is taken from q_d as it is.
/// Never throws: invalid params, a non-finite angle, a q_d that is not a unit quaternion
/// or does not decompose with these roll and yaw (to 1e-6), or a non-finite path point
/// give valid = false and the reason. An empty path is valid and stays empty.
PoseCorrection correct_pose(const std::vector<Eigen::Vector3d>& path_aligned_m, double roll_rad,
                            double yaw_rad, const Eigen::Quaterniond& aligned_from_lidar,
                            const PoseCorrectionParams& params = {});

}  // namespace flisp::ugv

// The FLISP UGV planner (paper section IV-A) as one call: a LiDAR scan and the
// accelerometer's specific force in, a path along the tunnel out.
//
// Every stage of docs/ugv_planner.md: attitude, dynamic binning, curvature
// classification and fit, centreline, Bayesian outlier correction, floor
// projection, pose correction, obstacle detection, Firefly avoidance and pruning in
// plan(); the step-loss stop, which needs the frames before, in UgvPlanner.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/aligned_cloud.h"
#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/curvature_fitting.h"
#include "components/ugv_planner/floor_projection.h"
#include "components/ugv_planner/lateral_avoidance.h"
#include "components/ugv_planner/stage_timer.h"
#include "components/ugv_planner/step_loss.h"
#include "components/ugv_planner/ugv_planner_params.h"

namespace flisp::ugv {

enum class PlanStatus {
  ok,            ///< a path from every stage as designed
  degraded,      ///< a path, but some stage fell back (the reason says which and why)
  stopped,       ///< no path: the input is sound but shows no tunnel to plan in
  invalid_input  ///< no path: the cloud, the specific force or the parameters are unusable
};
const char* to_string(PlanStatus status);

/// The result of one planning cycle.
struct UgvPlan {
  PlanStatus status = PlanStatus::invalid_input;
  /// Human-readable: for ok a one-line summary; otherwise what went wrong, with values.
  std::string reason;
  /// Path points in the LiDAR frame (x forward, y left, z up), metres, on the floor,
  /// ordered away from the vehicle out to path_horizon_m: one per bin, less the
  /// collinear points pruning removed. Empty unless status is ok or degraded.
  std::vector<Eigen::Vector3d> path_m;
  /// The tunnel's centreline on the floor as stages 1-6 found it (P_fit: the
  /// centreline of eq. 9, corrected (Alg. 1) and on the floor profile), before pose
  /// correction and obstacle avoidance moved the path off it; LiDAR frame (the
  /// exact q_d^-1), one point per bin, not pruned. Empty whenever path_m is. The
  /// UAV planner's P_h is projected from it (paper IV-B).
  std::vector<Eigen::Vector3d> centreline_m;

  // What the stages found (zero/identity where a stage did not run).
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  ///< eq. (1): the LiDAR's heading relative to the tunnel, + left
  /// q_d of eq. (2): LiDAR to tunnel-aligned coordinates (x along the tunnel, z up).
  Eigen::Quaterniond aligned_from_lidar = Eigen::Quaterniond::Identity();
  double tunnel_diameter_m = 0.0;
  bool tunnel_diameter_estimated = false;
  double step_m = 0.0;  ///< eq. (3)
  SegmentShape shape = SegmentShape::straight;
  std::size_t outliers_corrected = 0;
  /// Stage 6: how the floor profile went (a fallback to the cross-section's invert
  /// unless ok or sparse).
  FloorProjectionStatus floor = FloorProjectionStatus::invalid_input;
  /// Stage 7: cloud points inside the safety corridor of the checked path.
  std::size_t obstacle_points = 0;
  /// Stage 8: the obstacle clusters passed, each at its lateral offset.
  std::vector<AvoidedCluster> avoided;
  /// Stage 9: whether the pose correction of eq. (21)-(24) shaped the path (false
  /// when it failed), over how many points, and how many collinear points pruning
  /// removed.
  bool pose_correction_applied = false;
  /// How far the path's start was moved sideways onto the vehicle (vehicle_entry.h),
  /// aligned frame, + left; 0 when it was not.
  double vehicle_entry_m = 0.0;
  std::size_t pose_transition_points = 0;
  std::size_t points_pruned = 0;
  /// Stage 10's input: how far ahead (aligned x, m) the scan shows measured tunnel
  /// boundaries or floor.
  double view_reach_m = 0.0;
  /// Per stage ("input", "attitude", "align", "binning", "curvature_fit", "centreline",
  /// "outliers", "near_path", "floor", "pose_correction", "obstacles", "avoidance" (only when
  /// something blocks the corridor), "vehicle_entry", "pruning") and "total", in
  /// milliseconds.
  StageTimings timings;
};

/// Plans on one scan. `cloud`: LiDAR frame, metres, organized or not (see
/// CloudView). `specific_force_mps2`: the accelerometer's reading in the LiDAR frame,
/// m/s^2 (about +9.81 on z when level). Never throws on bad data or parameters: they
/// give status invalid_input or stopped with the reason.
UgvPlan plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
             const UgvPlannerParams& params);

/// Buffers one planning cycle reuses from the one before (no allocation per frame
/// once they have grown to a scan's size).
struct PlanWorkspace {
  AlignedCloud aligned;
};

/// plan() with the caller's workspace.
UgvPlan plan_with(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                  const UgvPlannerParams& params, PlanWorkspace& workspace);

/// The planner for a stream of scans from one vehicle: plan() as above, plus what
/// needs the frames before (the step-loss stop, stage 10). One instance per vehicle;
/// not thread-safe.
class UgvPlanner {
 public:
  /// Throws std::invalid_argument with UgvPlannerParams::validate()'s message.
  explicit UgvPlanner(const UgvPlannerParams& params);

  UgvPlan plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2);
  /// Forgets the frames before (a new run, or a jump in the data, e.g. a replay seek).
  void reset();

  const UgvPlannerParams& params() const { return params_; }

 private:
  UgvPlannerParams params_;
  PlanWorkspace workspace_;
  StepLossMonitor step_loss_;
};

}  // namespace flisp::ugv

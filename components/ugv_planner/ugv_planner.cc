#include "components/ugv_planner/ugv_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/ugv_planner/aligned_cloud.h"
#include "components/ugv_planner/attitude_estimation.h"
#include "components/ugv_planner/bayesian_outliers.h"
#include "components/ugv_planner/centreline.h"
#include "components/ugv_planner/dynamic_binning.h"
#include "components/ugv_planner/floor_projection.h"
#include "components/ugv_planner/input_checks.h"
#include "components/ugv_planner/obstacle_detection.h"

namespace flisp::ugv {

namespace {

// The low set's ceiling is this far above the highest point an obstacle box can
// reach over the invert, so it never cuts into a stage's region (a path on the
// curved floor beside the invert, a box tilted with the floor).
constexpr double kCeilingMarginM = 0.5;
// Points more than this behind the LiDAR are not kept: the path starts ahead of it.
constexpr float kBehindMarginM = 0.5f;

// The stages in order, filling `plan`; returns early with status and reason set.
void run_stages(const CloudView& cloud, const Eigen::Vector3d& specific_force,
                const UgvPlannerParams& params, PlanWorkspace& workspace, UgvPlan& plan) {
  std::vector<std::string> warnings;
  auto finish = [&plan](PlanStatus status, const std::string& reason) {
    plan.status = status;
    plan.reason = reason;
  };

  {
    ScopedStageTimer timer(plan.timings, "input");
    const std::string bad_params = params.validate();
    if (!bad_params.empty()) return finish(PlanStatus::invalid_input, "parameters: " + bad_params);
    const CloudSummary summary = summarize_cloud(cloud, params.input);
    const std::string bad_cloud = check_cloud(cloud, summary, params.input);
    if (!bad_cloud.empty()) return finish(PlanStatus::invalid_input, "cloud: " + bad_cloud);
    const std::string bad_imu = check_specific_force(specific_force, params.input);
    if (!bad_imu.empty()) return finish(PlanStatus::invalid_input, "imu: " + bad_imu);
    if (summary.inf_points > 0) {
      warnings.push_back(std::to_string(summary.inf_points) +
                         " points with infinite coordinates were ignored");
    }
  }

  AttitudeEstimate attitude;
  {
    ScopedStageTimer timer(plan.timings, "attitude");
    attitude = estimate_attitude(cloud, specific_force, params.attitude);
  }
  plan.roll_rad = attitude.roll_pitch.roll_rad;
  plan.pitch_rad = attitude.roll_pitch.pitch_rad;
  plan.yaw_rad = attitude.yaw.yaw_rad;
  plan.aligned_from_lidar = attitude.aligned_from_lidar;
  plan.tunnel_diameter_m = attitude.tunnel_diameter_m;
  plan.tunnel_diameter_estimated = attitude.diameter_estimated;
  const TunnelCrossSection& section = attitude.cross_section;
  if (!section.valid) {
    return finish(PlanStatus::stopped, "no tunnel walls in view: " + section.reason);
  }
  if (!attitude.yaw.valid) warnings.push_back(attitude.yaw.reason);
  if (!attitude.diameter_estimated) {
    const double estimated = 2.0 * section.radius_m;
    if (std::abs(estimated - attitude.tunnel_diameter_m) >
        params.attitude.diameter_mismatch_fraction * attitude.tunnel_diameter_m) {
      std::ostringstream out;
      out << "the walls fit a diameter of " << estimated
          << " m, the configured tunnel_diameter_m is " << attitude.tunnel_diameter_m << " m";
      warnings.push_back(out.str());
    }
  }

  // Stages 2-8 read only the points ahead and below the height they look at, in
  // the aligned frame (aligned_cloud.h).
  const double band_half = params.binning.edge_band_half_height_m;
  {
    ScopedStageTimer timer(plan.timings, "align");
    AlignedRegion region;
    region.min_x_m = -kBehindMarginM;
    const double invert_z = section.centre_z_m - section.radius_m;
    region.low_ceiling_at_origin_m = static_cast<float>(
        invert_z + params.obstacles.max_height_above_path_m + kCeilingMarginM);
    region.ceiling_grade = static_cast<float>(params.floor_projection.max_floor_grade);
    region.band_min_z_m = static_cast<float>(section.centre_z_m - band_half);
    region.band_max_z_m = static_cast<float>(section.centre_z_m + band_half);
    make_aligned_cloud(cloud, attitude.aligned_from_lidar, region, params.input,
                       workspace.aligned);
  }
  const CloudView low = workspace.aligned.low.view();
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();

  BoundaryBins bins;
  {
    ScopedStageTimer timer(plan.timings, "binning");
    plan.step_m = dynamic_step_m(attitude.yaw.yaw_rad, params.binning);
    bins = bin_boundaries(workspace.aligned.band.view(), identity, plan.step_m,
                          section.centre_z_m - band_half, section.centre_z_m + band_half,
                          params.binning, params.input);
    assign_walls(bins, section.centre_y_m, 0.5 * attitude.tunnel_diameter_m);
    apply_edge_continuity(bins, params.binning.edge_max_jump_m);
  }

  FittedBoundaries boundaries;
  {
    ScopedStageTimer timer(plan.timings, "curvature_fit");
    boundaries = fit_boundaries(bins, attitude.tunnel_diameter_m, params.fit);
  }
  plan.shape = boundaries.shape;
  if (!boundaries.valid) return finish(PlanStatus::stopped, boundaries.reason);
  if (!boundaries.warning.empty()) warnings.push_back(boundaries.warning);

  std::vector<Eigen::Vector2d> initial;
  {
    ScopedStageTimer timer(plan.timings, "centreline");
    initial = centreline(boundaries.left, boundaries.right);
  }

  OutlierCorrection corrected;
  {
    ScopedStageTimer timer(plan.timings, "outliers");
    corrected = correct_outliers(initial, params.outliers);
  }
  plan.outliers_corrected = corrected.corrected.size();

  std::vector<Eigen::Vector3d> floor_path;  // stage 6, in the aligned frame
  {
    ScopedStageTimer timer(plan.timings, "floor");
    const FloorProfile profile = project_path_onto_floor(low, identity, corrected.path,
                                                         params.floor_projection, params.input);
    plan.floor = profile.status;
    if (profile.status == FloorProjectionStatus::sparse) warnings.push_back(profile.reason);
    if (profile.has_profile()) {
      floor_path = profile.path_m;
    } else {
      // No floor profile (water, silt, a blind floor): the invert of the stage-1
      // cross-section, level, directly under the axis.
      warnings.push_back(profile.reason + "; path height from the tunnel cross-section's invert");
      const double invert_z = section.centre_z_m - section.radius_m;
      floor_path.reserve(corrected.path.size());
      for (const Eigen::Vector2d& p : corrected.path) floor_path.emplace_back(p.x(), p.y(), invert_z);
    }
  }

  {
    ScopedStageTimer timer(plan.timings, "obstacles");
    const ObstacleDetection obstacles =
        detect_obstacles(low, floor_path, params.obstacles, Eigen::Vector3d::UnitZ());
    plan.obstacle_points = obstacles.points.size();
    if (obstacles.blocked()) {
      // Until Firefly avoidance (stage 8) exists, an obstacle in the corridor stops.
      const ObstaclePoint& first = obstacles.points[obstacles.segment_hits
                                                        [obstacles.first_blocked_segment].front()];
      std::ostringstream out;
      out << obstacles.points.size() << " obstacle points in the safety corridor, the nearest "
          << first.arc_length_m << " m along the path, " << first.lateral_offset_m
          << " m to the side, " << first.height_above_path_m
          << " m high; avoidance (stage 8) is not built";
      return finish(PlanStatus::stopped, out.str());
    }
  }
  const Eigen::Quaterniond lidar_from_aligned = attitude.aligned_from_lidar.conjugate();
  plan.path_m.reserve(floor_path.size());
  for (const Eigen::Vector3d& p : floor_path) plan.path_m.push_back(lidar_from_aligned * p);

  for (const Eigen::Vector3d& p : plan.path_m) {
    if (!p.allFinite()) {
      plan.path_m.clear();
      return finish(PlanStatus::stopped, "the path has non-finite points (a planner bug)");
    }
  }

  if (!warnings.empty()) {
    std::string reason;
    for (const auto& w : warnings) reason += (reason.empty() ? "" : "; ") + w;
    return finish(PlanStatus::degraded, reason);
  }
  std::ostringstream summary;
  summary << to_string(plan.shape) << " tunnel of diameter " << plan.tunnel_diameter_m << " m"
          << (plan.tunnel_diameter_estimated ? " (estimated)" : "") << ", yaw " << plan.yaw_rad
          << " rad, " << plan.path_m.size() << " points every " << plan.step_m << " m, "
          << plan.outliers_corrected << " outliers corrected";
  finish(PlanStatus::ok, summary.str());
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return "ok";
    case PlanStatus::degraded:
      return "degraded";
    case PlanStatus::stopped:
      return "stopped";
    case PlanStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

UgvPlan plan_with(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                  const UgvPlannerParams& params, PlanWorkspace& workspace) {
  UgvPlan result;
  {
    ScopedStageTimer timer(result.timings, "total");
    run_stages(cloud, specific_force_mps2, params, workspace, result);
    if (result.status != PlanStatus::ok && result.status != PlanStatus::degraded) {
      result.path_m.clear();
    }
  }
  return result;
}

UgvPlan plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
             const UgvPlannerParams& params) {
  PlanWorkspace workspace;
  return plan_with(cloud, specific_force_mps2, params, workspace);
}

UgvPlanner::UgvPlanner(const UgvPlannerParams& params) : params_(params) {
  const std::string problem = params_.validate();
  if (!problem.empty()) throw std::invalid_argument("UGV planner parameters: " + problem);
}

UgvPlan UgvPlanner::plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2) {
  return plan_with(cloud, specific_force_mps2, params_, workspace_);
}

void UgvPlanner::reset() {}

}  // namespace flisp::ugv

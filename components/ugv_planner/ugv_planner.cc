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
#include "components/ugv_planner/lateral_avoidance.h"
#include "components/ugv_planner/obstacle_detection.h"
#include "components/ugv_planner/path_pruning.h"
#include "components/ugv_planner/pose_correction.h"
#include "components/ugv_planner/vehicle_entry.h"

namespace flisp::ugv {

namespace {

// The low set's ceiling is this far above the highest point an obstacle box can
// reach over the invert, so it never cuts into a stage's region (a path on the
// curved floor beside the invert, a box tilted with the floor).
constexpr double kCeilingMarginM = 0.5;
// Points more than this behind the LiDAR are not kept: the path starts ahead of it.
constexpr float kBehindMarginM = 0.5f;
// Stage 6's IRLS weight of a floor station that the fit did not down-weight
// (Huber's weight is 1 within huber_threshold_m of the profile).
constexpr double kTrustedFloorWeight = 0.9;
// Stage 8's floor depth is the median over this many of the first such stations
// (0.5 m apart: the first few metres of floor in view).
constexpr std::size_t kFloorDepthStations = 9;
// Added to the near-path selection's half-width (float rounding, the floor
// profile's bucket edges).
constexpr double kNearPathMarginM = 0.3;

// How far ahead the scan itself shows the tunnel (stage 10's input): the farthest
// bin with a measured (not inferred) boundary point, or observed floor station,
// whichever is farther. A path is always extrapolated to the horizon; this is the
// part of it that rests on evidence. The floor counts because a sluice gate hides
// the boundary band beyond it while its opening still shows the floor.
double view_reach_m(const FittedBoundaries& boundaries, const FloorProfile& profile) {
  double reach = 0.0;
  for (std::size_t i = 0; i < boundaries.path_points; ++i) {
    if (boundaries.left_measured[i]) reach = std::max(reach, boundaries.left[i].x());
    if (boundaries.right_measured[i]) reach = std::max(reach, boundaries.right[i].x());
  }
  for (const FloorStation& station : profile.stations) {
    if (station.weight > 0.0) reach = std::max(reach, station.x_m);
  }
  return reach;
}

// Stage 9, eq. (21)-(24), applied before the corridor check so that stages 7-8
// check the path the vehicle will drive: the correction bends the near path
// towards the vehicle's heading (by up to ~0.7 m at 0.35 rad of yaw), and the
// paper's order (correction last) would leave that bend unchecked. Returns the
// corrected path in the aligned frame (where the low points are).
std::vector<Eigen::Vector3d> pose_corrected(const std::vector<Eigen::Vector3d>& floor_path,
                                            const AttitudeEstimate& attitude,
                                            const UgvPlannerParams& params, UgvPlan& plan,
                                            std::vector<std::string>& warnings) {
  const PoseCorrection corrected =
      correct_pose(floor_path, attitude.roll_pitch.roll_rad, attitude.yaw.yaw_rad,
                   attitude.aligned_from_lidar, params.pose_correction);
  if (!corrected.valid) {
    warnings.push_back("pose correction: " + corrected.reason + "; the exact transform is used");
    return floor_path;
  }
  plan.pose_correction_applied = true;
  plan.pose_transition_points = corrected.transition_points;
  std::vector<Eigen::Vector3d> aligned;
  aligned.reserve(corrected.path_m.size());
  for (const Eigen::Vector3d& p : corrected.path_m) aligned.push_back(attitude.aligned_from_lidar * p);
  return aligned;
}

// How far pose correction (eq. 21-24) can move a point of the path sideways: it
// turns point i about point 0 by at most (|psi_i| + |phi_i|), eq. (23), so by at
// most that times |p_i - p_0| (plus 10 % for the height the 2D path lacks).
double pose_correction_shift_bound_m(const std::vector<Eigen::Vector2d>& path,
                                     const AttitudeEstimate& attitude,
                                     const PoseCorrectionParams& params) {
  if (path.size() < 2) return 0.0;
  const double yaw = std::abs(params.yaw_shrink * attitude.yaw.yaw_rad);
  const double roll = std::abs(params.roll_shrink * attitude.roll_pitch.roll_rad);
  const std::size_t n_t = transition_point_count(path.size(), yaw);
  double bound = 0.0;
  for (std::size_t i = 1; i < n_t && i < path.size(); ++i) {
    bound = std::max(bound, transition_angle_rad(yaw + roll, i, n_t) * (path[i] - path[0]).norm());
  }
  return 1.1 * bound;
}

// How far start_at_vehicle() can move a point of the path sideways: the vehicle's
// (the LiDAR's, y = 0) offset from the path's start, times lateral_shrink.
double entry_shift_bound_m(const std::vector<Eigen::Vector2d>& path,
                           const PoseCorrectionParams& params) {
  return path.empty() ? 0.0 : params.lateral_shrink * std::abs(path.front().y());
}

// Stage 8's view of the cross-section at the vehicle: R_pipe, how deep the floor
// under the path lies below the axis (R for a clean circular invert, less on silt),
// the path's offset from the axis and the vehicle's. The depth is the median over
// the first floor stations observed and not down-weighted by the profile's fit
// (stage 6), not the path's first point: the floor beside the vehicle is out of the
// LiDAR's view, and the profile's start there follows whatever its first stations
// hold (a person's feet, a lone return off a leg): 0.18-0.7 m too high in the closed
// loop, which made the floor across the tunnel an obstacle. Without such stations,
// the path's start (the cross-section's invert when there is no profile).
FloorCrossSection floor_cross_section(const TunnelCrossSection& section, double diameter_m,
                                      const Eigen::Vector3d& path_start,
                                      const FloorProfile& profile) {
  FloorCrossSection floor;
  floor.radius_m = 0.5 * diameter_m;
  std::vector<double> depths;
  for (const FloorStation& station : profile.stations) {
    if (station.weight < kTrustedFloorWeight) continue;
    depths.push_back(section.centre_z_m - station.z_m);
    if (depths.size() == kFloorDepthStations) break;
  }
  double depth = section.centre_z_m - path_start.z();
  if (!depths.empty()) {
    const auto middle = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
    std::nth_element(depths.begin(), middle, depths.end());
    depth = *middle;
  }
  floor.floor_depth_m = std::clamp(depth, 0.0, floor.radius_m);
  floor.path_offset_from_axis_m = path_start.y() - section.centre_y_m;
  floor.vehicle_offset_from_axis_m = -section.centre_y_m;  // the LiDAR is at y = 0
  return floor;
}

// Stage 8's parameters, with the height band and blocking rule of stage 7 (one
// source for both, so the avoidance treats as obstacles what the check finds).
LateralAvoidanceParams avoidance_params(const UgvPlannerParams& params) {
  LateralAvoidanceParams avoidance = params.avoidance;
  avoidance.gather.min_height_m = params.obstacles.min_height_above_path_m;
  avoidance.gather.max_height_m = params.obstacles.max_height_above_path_m;
  avoidance.gather.min_point_range_m = params.obstacles.min_point_range_m;
  avoidance.min_points_to_block = params.obstacles.min_points_to_block;
  return avoidance;
}

// Highest point a stage-8 search can look at above the invert beside the path: the
// box top over the floor's rise at the edge of the searched width.
double highest_obstacle_point_above_invert_m(const UgvPlannerParams& params, double radius_m) {
  const FireflyParams& f = params.avoidance.firefly;
  // Eq. (17)-(18)'s limit, as stage 8 computes it, plus the clearance it keeps.
  const double search_edge_m = LateralCost({}, radius_m, f).limit_m() + f.required_clearance_m();
  const FloorCrossSection clean_invert{radius_m, radius_m, 0.0};
  return params.obstacles.max_height_above_path_m + clean_invert.floor_rise_m(search_edge_m);
}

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
  if (section.robust) {
    std::ostringstream out;
    out << "the walls beside the LiDAR fit a circle only without " << section.crop_points - section.points
        << " of their " << section.crop_points
        << " crop points (a gate face, people or a vehicle beside it): robust fit, RMS "
        << section.rms_m << " m";
    warnings.push_back(out.str());
  }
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
        invert_z +
        highest_obstacle_point_above_invert_m(params, 0.5 * attitude.tunnel_diameter_m) +
        kCeilingMarginM);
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
  bool straight_fallback = false;
  {
    ScopedStageTimer timer(plan.timings, "curvature_fit");
    boundaries = fit_boundaries(bins, attitude.tunnel_diameter_m, params.fit);
  }
  if (!boundaries.valid) {
    // Too few boundary points ahead (a gate hides the band beyond it): follow the
    // walls beside the vehicle. Stages 7-8 still check every metre of it, and the
    // step-loss stop watches how far the floor is seen.
    straight_fallback = true;
    const std::string why = boundaries.reason;
    boundaries = straight_boundaries(bins, section.centre_y_m, 0.5 * attitude.tunnel_diameter_m,
                                     params.fit);
    if (!boundaries.valid) return finish(PlanStatus::stopped, why);
    boundaries.warning = why + "; " + boundaries.warning;
  }
  plan.shape = boundaries.shape;
  if (!boundaries.warning.empty()) warnings.push_back(boundaries.warning);

  std::vector<Eigen::Vector2d> initial;
  {
    ScopedStageTimer timer(plan.timings, "centreline");
    initial = centreline(boundaries, 0.5 * attitude.tunnel_diameter_m);
  }

  OutlierCorrection corrected;
  {
    ScopedStageTimer timer(plan.timings, "outliers");
    corrected = correct_outliers(initial, params.outliers);
  }
  plan.outliers_corrected = corrected.corrected.size();

  // Stages 6-7 look at most a corridor's width beside the path (stage 8, which
  // looks wider, reads all low points).
  {
    ScopedStageTimer timer(plan.timings, "near_path");
    const double half_width =
        std::max(params.floor_projection.band_half_width_m, params.obstacles.lateral_half_width_m) +
        pose_correction_shift_bound_m(corrected.path, attitude, params.pose_correction) +
        entry_shift_bound_m(corrected.path, params.pose_correction) + kNearPathMarginM;
    select_near_path(workspace.aligned.low, corrected.path, half_width, workspace.aligned.near);
  }
  const CloudView near = workspace.aligned.near.view();

  std::vector<Eigen::Vector3d> floor_path;  // stage 6, in the aligned frame
  FloorProfile profile;
  {
    ScopedStageTimer timer(plan.timings, "floor");
    profile = project_path_onto_floor(near, identity, corrected.path, params.floor_projection,
                                      params.input);
    plan.floor = profile.status;
    plan.view_reach_m = view_reach_m(boundaries, profile);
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

  if (straight_fallback) {
    // Without boundaries ahead the path rests on the walls beside the vehicle only:
    // it ends half a vehicle and a margin short of the farthest floor or boundary
    // seen (a closed gate or a blockage lies just beyond), and where that leaves
    // less than step_loss.min_reach_m there is nothing to plan.
    const double end_x = plan.view_reach_m - params.avoidance.reach_m();
    std::size_t keep = 0;
    while (keep < floor_path.size() && floor_path[keep].x() <= end_x) ++keep;
    if (keep < 2 || floor_path[keep - 1].x() < params.step_loss.min_reach_m) {
      std::ostringstream out;
      out << "no tunnel boundaries ahead, and floor is seen only " << plan.view_reach_m
          << " m ahead (step_loss.min_reach_m = " << params.step_loss.min_reach_m << " m)";
      return finish(PlanStatus::stopped, out.str());
    }
    floor_path.resize(keep);
    std::ostringstream out;
    out << "the path ends where the view does, " << floor_path.back().x() << " m ahead";
    warnings.push_back(out.str());
  }

  // P_fit, the tunnel's centreline on the floor, before pose correction and avoidance.
  const Eigen::Quaterniond lidar_from_aligned = attitude.aligned_from_lidar.conjugate();
  plan.centreline_m.reserve(floor_path.size());
  for (const Eigen::Vector3d& p : floor_path) plan.centreline_m.push_back(lidar_from_aligned * p);

  // Stage 8's cross-section: R, the floor's depth, the centreline's offset at its start.
  const FloorCrossSection floor_section =
      floor_cross_section(section, attitude.tunnel_diameter_m, floor_path.front(), profile);
  std::vector<Eigen::Vector3d> drive_path;  // the path to drive, aligned frame
  {
    ScopedStageTimer timer(plan.timings, "pose_correction");
    drive_path = pose_corrected(floor_path, attitude, params, plan, warnings);
  }

  ObstacleDetection obstacles;
  {
    ScopedStageTimer timer(plan.timings, "obstacles");
    obstacles = detect_obstacles(near, drive_path, params.obstacles, Eigen::Vector3d::UnitZ());
  }
  plan.obstacle_points = obstacles.points.size();

  if (obstacles.blocked()) {
    ScopedStageTimer timer(plan.timings, "avoidance");
    const LateralAvoidance avoided = avoid_obstacles(
        low, drive_path, Eigen::Vector3d::UnitZ(), obstacles,
        floor_section,
        avoidance_params(params));
    plan.avoided = avoided.clusters;
    if (avoided.status == AvoidanceStatus::infeasible) {
      return finish(PlanStatus::stopped, "blocked: " + avoided.reason);
    }
    if (avoided.status == AvoidanceStatus::invalid_input) {
      return finish(PlanStatus::stopped, "obstacle avoidance failed: " + avoided.reason);
    }
    drive_path = avoided.path_m;
  }

  {
    // The start moved onto the vehicle (vehicle_entry.h), after stages 7-8 so that
    // their floor model (the path along the axis) holds; the moved part, to the first
    // point left where it was, is checked with stage 7's corridor (its floor raised by
    // the floor's rise across it) and kept only when nothing is in it.
    ScopedStageTimer timer(plan.timings, "vehicle_entry");
    FloorCrossSection entry_floor = floor_section;
    entry_floor.path_offset_from_axis_m = drive_path.front().y() - section.centre_y_m;
    VehicleEntry entry =
        start_at_vehicle(drive_path, 0.0, params.pose_correction.lateral_shrink,
                         params.pose_correction.entry_max_heading_rad, entry_floor);
    if (entry.moved_points > 0) {
      const std::size_t end = std::min(entry.moved_points + 1, entry.path_m.size());
      const std::vector<Eigen::Vector3d> moved(entry.path_m.begin(),
                                               entry.path_m.begin() + static_cast<std::ptrdiff_t>(end));
      // Stage 7's boxes are flat: off the axis the circular floor rises across them,
      // by at most this at the entry's farthest point from the axis.
      const double farthest = std::max(std::abs(entry_floor.path_offset_from_axis_m),
                                       std::abs(floor_section.vehicle_offset_from_axis_m));
      ObstacleDetectionParams entry_corridor = params.obstacles;
      entry_corridor.checked_fraction = 1.0;
      const double rise = entry_floor.floor_rise_m(farthest + entry_corridor.lateral_half_width_m) -
                          entry_floor.floor_rise_m(farthest);
      entry_corridor.min_height_above_path_m += rise;
      if (entry_corridor.min_height_above_path_m >= entry_corridor.max_height_above_path_m) {
        // So far up the invert that the floor climbs out of the corridor's box: no
        // vehicle drives there (and stage 7's box would be empty).
        std::ostringstream out;
        out << "blocked: the way from the vehicle onto the path (" << std::abs(entry.offset_m)
            << " m aside) crosses floor rising " << rise << " m across the corridor";
        return finish(PlanStatus::stopped, out.str());
      }
      if (moved.size() >= 2 &&
          detect_obstacles(near, moved, entry_corridor, Eigen::Vector3d::UnitZ()).blocked()) {
        // The vehicle cannot get onto the path without passing that close to an
        // obstacle (one crossing in front of it, one it is beside): it waits.
        std::ostringstream out;
        out << "blocked: the way from the vehicle onto the path (" << std::abs(entry.offset_m)
            << " m aside, over " << moved.back().x() << " m) passes an obstacle closer than "
            << params.obstacles.lateral_half_width_m << " m";
        return finish(PlanStatus::stopped, out.str());
      }
      plan.vehicle_entry_m = entry.offset_m;
      drive_path = std::move(entry.path_m);
    }
  }

  {
    ScopedStageTimer timer(plan.timings, "pruning");
    std::vector<Eigen::Vector3d> lidar_path;
    lidar_path.reserve(drive_path.size());
    for (const Eigen::Vector3d& p : drive_path) lidar_path.push_back(lidar_from_aligned * p);
    const PathPruning pruned = prune_collinear_points(lidar_path, params.path_pruning);
    if (pruned.valid) {
      plan.points_pruned = lidar_path.size() - pruned.path_m.size();
      plan.path_m = pruned.path_m;
    } else {
      warnings.push_back("pruning: " + pruned.reason + "; the path is not pruned");
      plan.path_m = std::move(lidar_path);
    }
  }

  for (const Eigen::Vector3d& p : plan.path_m) {
    if (!p.allFinite()) {
      plan.path_m.clear();
      plan.centreline_m.clear();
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
          << plan.outliers_corrected << " outliers corrected, " << plan.avoided.size()
          << " obstacles avoided";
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
      result.centreline_m.clear();
    }
  }
  return result;
}

UgvPlan plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
             const UgvPlannerParams& params) {
  PlanWorkspace workspace;
  return plan_with(cloud, specific_force_mps2, params, workspace);
}

namespace {
const UgvPlannerParams& checked(const UgvPlannerParams& params) {
  const std::string problem = params.validate();
  if (!problem.empty()) throw std::invalid_argument("UGV planner parameters: " + problem);
  return params;
}
}  // namespace

UgvPlanner::UgvPlanner(const UgvPlannerParams& params)
    : params_(checked(params)), step_loss_(params_.step_loss) {}

UgvPlan UgvPlanner::plan(const CloudView& cloud, const Eigen::Vector3d& specific_force_mps2) {
  UgvPlan result = plan_with(cloud, specific_force_mps2, params_, workspace_);
  // Stage 10 watches the frames that made a path; a frame refused for its own
  // reasons (bad input, no tunnel, blocked) says nothing about the view collapsing.
  if (result.status != PlanStatus::ok && result.status != PlanStatus::degraded) return result;
  if (step_loss_.update(result.view_reach_m).stopped) {
    result.status = PlanStatus::stopped;
    result.reason = "step loss: " + step_loss_.reason();
    result.path_m.clear();
    result.centreline_m.clear();
  }
  return result;
}

void UgvPlanner::reset() { step_loss_.reset(); }

}  // namespace flisp::ugv

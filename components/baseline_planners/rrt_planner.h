// Method II of the paper (section VI: "Graph-based", LIO-SAM + Informed RRT*) as
// a plain library: one LiDAR frame and the accelerometer's specific force in, a
// path from the vehicle to the goal at the 25 m horizon out, planned by OMPL's
// ompl::geometric::InformedRRTstar in the plane over the same inflated grid as
// Method III (local_obstacle_map.h), with the time of each stage.
//
// Stopping rule (section VI-B, "Threshold Calibration"): the search stops at the
// first solution whose smoothness S (section VI-A) is under
// smoothness_threshold_rad (10 rad), or when max_planning_time_s (Table III: 8 s)
// runs out. The samples come from a generator seeded with `seed` every frame, so
// a frame that ends by the threshold is planned identically each time.
// OMPL's headers stay in the .cc files.
//
//   flisp::baseline::RrtPlannerParams params;                 // Table III defaults
//   const flisp::baseline::BaselinePlan plan =
//       flisp::baseline::plan_informed_rrt_star(view, f, params);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "components/baseline_planners/baseline_plan.h"
#include "components/baseline_planners/local_map_params.h"
#include "components/ugv_planner/cloud_view.h"

namespace flisp::baseline {

struct RrtPlannerParams {
  LocalMapParams map;
  /// Distance of the goal from the vehicle [m] (Table III, Method II: 25 m).
  double horizon_m = 25.0;
  /// Time budget of the search per frame [s] (Table III: 8 s).
  double max_planning_time_s = 8.0;
  /// A solution with S below this ends the search [rad] (Table III: 10 rad).
  double smoothness_threshold_rad = 10.0;
  /// RRT*'s steering range: the longest edge added per iteration [m]. Not given
  /// by the paper; S counts a turn per vertex, so it sets how many there are.
  double range_m = 1.0;
  /// The goal is reached within this distance of the goal cell's centre [m].
  double goal_tolerance_m = 0.5;
  /// Fraction of samples drawn at the goal (OMPL's RRT* default 0.05).
  double goal_bias = 0.05;
  /// Seed of the sample generator, the same for every frame.
  std::uint64_t seed = 1;

  /// "" or the first problem, naming the field, its value and the allowed range.
  std::string validate() const;
};

/// Plans on one frame: input checks, rasterization, inflation (as plan_astar), then
/// the goal choice and Informed RRT* from the vehicle to the goal disc. Status ok:
/// S under the threshold; degraded: the time ran out with a solution whose S is
/// not (the path is given); stopped: no goal, or no solution in time. The path is
/// the tree's vertices from the vehicle to the goal, lifted onto the local floor.
/// search_effort counts RRT* iterations. Never throws on bad data or parameters.
BaselinePlan plan_informed_rrt_star(const ugv::CloudView& cloud,
                                    const Eigen::Vector3d& specific_force_mps2,
                                    const RrtPlannerParams& params);

}  // namespace flisp::baseline

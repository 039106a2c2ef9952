// Method III of the paper (section VI: "Filter-based", Fast-LIO2 + grid A*) as a
// plain library: one LiDAR frame and the accelerometer's specific force in, a
// path from the vehicle to the goal at the 30 m horizon out, with the time of
// each stage of Fig. 23 (rasterization, inflation, search). No map is kept from
// frame to frame; the paper's sliding window of a SLAM map is here the current
// frame's window (docs/baselines.md).
//
//   flisp::baseline::AstarPlannerParams params;               // Table III defaults
//   const flisp::baseline::BaselinePlan plan = flisp::baseline::plan_astar(view, f, params);
//   // plan.status, plan.reason, plan.path_m (LiDAR frame), plan.timings
#pragma once

#include <Eigen/Core>
#include <string>

#include "components/baseline_planners/baseline_plan.h"
#include "components/baseline_planners/local_map_params.h"
#include "components/ugv_planner/cloud_view.h"

namespace flisp::baseline {

struct AstarPlannerParams {
  LocalMapParams map;
  /// Distance of the goal from the vehicle [m] (Table III, Method III: 30 m).
  double horizon_m = 30.0;

  /// "" or the first problem, naming the field, its value and the allowed range.
  std::string validate() const;
};

/// Plans on one frame: input checks, rasterization, inflation, goal choice and
/// 8-connected A* with the octile heuristic. The path is the A* path's turning
/// cells (the rest lie on its segments), lifted onto the local floor. Never throws
/// on bad data or parameters: they give invalid_input (or stopped) with the reason.
BaselinePlan plan_astar(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                        const AstarPlannerParams& params);

}  // namespace flisp::baseline

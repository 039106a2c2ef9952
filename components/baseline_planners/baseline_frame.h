// The steps of a frame both baselines take before their own search: the local
// obstacle map (build_local_map) with its counts in the plan, and the goal on it
// (choose_goal), each setting the plan's status and reason when it fails.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "components/baseline_planners/baseline_plan.h"
#include "components/baseline_planners/goal_selection.h"
#include "components/baseline_planners/local_obstacle_map.h"

namespace flisp::baseline {

/// build_local_map() into `map`, its timings, and its obstacle, unseen and blocked
/// cell counts into `plan`; false, with plan.status and reason set, when there is no map.
bool map_frame(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
               const LocalMapParams& params, double horizon_m, LocalObstacleMap& map,
               BaselinePlan& plan);

/// choose_goal() on `map`, with plan.goal_m set; nothing, with the plan stopped
/// and its reason, when no goal is reachable.
std::optional<GoalChoice> goal_of_frame(const LocalObstacleMap& map, double horizon_m,
                                        double inflation_radius_m, BaselinePlan& plan);

}  // namespace flisp::baseline

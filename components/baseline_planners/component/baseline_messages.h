// BaselinePlan to the wire, with the FLISP planner component's own helpers
// (components/ugv_planner/component/plan_messages.h), so a baseline's Path and
// PlannerStatus read exactly like ugv/flisp_planner's.
#pragma once

#include <Eigen/Core>
#include <string>

#include "components/baseline_planners/baseline_plan.h"
#include "flisp/msg/header.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"

namespace flisp::baseline {

/// The path message: `header` (the cloud's stamp and frame), one pose per path
/// point with a level heading about `up`, status and reason as ugv/flisp_planner
/// maps them (reason empty for ok).
msg::Path make_baseline_path(const BaselinePlan& plan, const msg::Header& header,
                             const Eigen::Vector3d& up);

/// The status message of planner `planner` ("astar", "rrt"): state, reason,
/// total_s [s] and the stages of `timings` (milliseconds, "total" left out) in seconds.
msg::PlannerStatus make_baseline_status(const std::string& planner, const msg::Header& header,
                                        msg::PlannerState state, const std::string& reason,
                                        double total_s, const ugv::StageTimings& timings);

}  // namespace flisp::baseline

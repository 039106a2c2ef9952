// UgvPlan to the wire: the Path and PlannerStatus messages of ugv/flisp_planner,
// and the mapping of the planner's status onto theirs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/ugv_planner.h"
#include "flisp/msg/header.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"

namespace flisp::ugv {

/// ok -> PLANNER_OK, degraded -> PLANNER_DEGRADED, stopped -> PLANNER_STOPPED,
/// invalid_input -> PLANNER_INVALID_INPUT.
msg::PlannerState planner_state_of(PlanStatus status);
/// ok, degraded -> PATH_VALID; stopped -> PATH_BLOCKED; invalid_input -> PATH_INVALID.
msg::PathStatus path_status_of(PlanStatus status);
/// The path status that goes with a planner state (STALE_INPUT, FAILED -> PATH_INVALID).
msg::PathStatus path_status_of(msg::PlannerState state);
const char* to_string(msg::PlannerState state);

/// Level headings along `points`: for each point the rotation whose x axis points
/// to the next point (the last point: from the one before), projected onto the
/// plane normal to `up`, and whose z axis is `up` (no roll or pitch against
/// gravity). With up = +z this is a rotation about z by atan2(dy, dx). Where two
/// points coincide (or lie on the up axis) the previous heading is kept; a lone
/// point faces +x projected.
std::vector<Eigen::Quaterniond> level_headings(const std::vector<Eigen::Vector3d>& points,
                                               const Eigen::Vector3d& up);

/// The path message: `header` (stamp and frame_id of the cloud), one pose per
/// path point with the same header and a level heading about `up`, status and
/// reason from the plan (reason empty for ok).
msg::Path make_path(const UgvPlan& plan, const msg::Header& header, const Eigen::Vector3d& up);

/// The centreline message: as make_path(), with the plan's centreline_m (the
/// tunnel's centreline on the floor before avoidance) as the poses; empty when the
/// path is.
msg::Path make_centreline(const UgvPlan& plan, const msg::Header& header,
                          const Eigen::Vector3d& up);

/// An empty path with `status` and `reason` (the vehicle stops rather than
/// follow an older path).
msg::Path make_empty_path(const msg::Header& header, msg::PathStatus status,
                          const std::string& reason);

/// The status message: planner "flisp", `state`, `reason`, `total_s`, and the
/// stages of `timings` (milliseconds, "total" left out) converted to seconds.
msg::PlannerStatus make_status(const msg::Header& header, msg::PlannerState state,
                               const std::string& reason, double total_s,
                               const StageTimings& timings);

}  // namespace flisp::ugv

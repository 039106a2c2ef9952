// The wire side of uav/flisp_planner: the UGV path message in, the UAV path and
// the planner status out, and the mapping of UavPlanStatus onto their states.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/uav_planner.h"
#include "components/ugv_planner/cloud_view.h"
#include "flisp/msg/header.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::uav {

/// ok -> PLANNER_OK, shortened -> PLANNER_DEGRADED, blocked -> PLANNER_STOPPED,
/// invalid_input -> PLANNER_INVALID_INPUT.
msg::PlannerState planner_state_of(UavPlanStatus status);
/// ok -> PATH_VALID, shortened -> PATH_PARTIAL (valid up to its last pose),
/// blocked -> PATH_BLOCKED, invalid_input -> PATH_INVALID.
msg::PathStatus path_status_of(UavPlanStatus status);

/// The UGV path's positions, in order.
std::vector<Eigen::Vector3d> positions_of(const msg::Path& path);
/// The up direction the UGV planner gave its poses (their z axis: level headings
/// about gravity's up); +z when the path has no poses or a pose's orientation is
/// not a usable rotation.
Eigen::Vector3d up_of(const msg::Path& path);

/// Sets `view` to the cloud's x, y, z in place and returns "", or returns why it
/// cannot (missing fields, float64 or the other byte order, sizes that do not add up).
std::string view_of(const msg::PointCloud& cloud, ugv::CloudView& view);

/// The UAV path message: `header`, one pose per waypoint with the same header and
/// a level heading to the next waypoint about `up`; status from the plan, reason
/// empty for ok.
msg::Path make_uav_path(const UavPlan& plan, const msg::Header& header, const Eigen::Vector3d& up);
/// An empty path with `status` and `reason` (the UAV holds).
msg::Path make_holding_path(const msg::Header& header, msg::PathStatus status,
                            const std::string& reason);
/// The status message: planner "flisp_uav", the stages of `timings` (ms, "total"
/// left out) in seconds.
msg::PlannerStatus make_uav_status(const msg::Header& header, msg::PlannerState state,
                                   const std::string& reason, double total_s,
                                   const ugv::StageTimings& timings);

}  // namespace flisp::uav

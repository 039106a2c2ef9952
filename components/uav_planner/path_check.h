// The final check of the UAV path: every constraint the stages promise, waypoint
// by waypoint from the near end, so that a path whose far part breaks one can be
// cut to its safe prefix (our deviation, docs/uav_planner.md "Safe prefix"):
// within eq. (25)'s communication sphere, at least min_flight_height_m above the
// floor, and every segment at least r_safe from every obstacle point (eq. (28)).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/uav_planner_params.h"

namespace flisp::uav {

struct PathCheck {
  /// Waypoints 0 .. safe_waypoints - 1 and the segments between them keep every
  /// constraint; == the path's size when all do.
  std::size_t safe_waypoints = 0;
  /// "" when all do; else what waypoint safe_waypoints breaks, e.g. "waypoint 29
  /// passes 0.17 m from a point (r_safe 0.8 m)" (its segment to the next one).
  std::string violation;
  /// The violation is r_safe's (eq. (28)), not the sphere's or the height's.
  bool clearance = false;
};

/// Checks `path` (one waypoint per reference point) against the constraints.
/// `segment_clearance_m[j]`: the distance from segment j (waypoints j, j + 1) to
/// its nearest obstacle point (OptimizerWorkspace::segment_clearance_m).
PathCheck check_path(const ReferencePaths& reference, const std::vector<Eigen::Vector3d>& path,
                     const std::vector<double>& segment_clearance_m, const UavPlannerParams& params);

}  // namespace flisp::uav

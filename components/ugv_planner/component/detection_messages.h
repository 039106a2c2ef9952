// The UGV planner's obstacles as flisp::msg::Detections, for the operator's
// monitor (output `detections` of ugv/flisp_planner).
#pragma once

#include <Eigen/Core>

#include "components/ugv_planner/obstacle_detection.h"
#include "components/ugv_planner/ugv_planner.h"
#include "flisp/msg/detections.h"
#include "flisp/msg/header.h"

namespace flisp::ugv {

/// One DETECTION_OBSTACLE per cluster stage 8 passed (UgvPlan::avoided): the
/// stretch of the safety corridor its points fill. The planner keeps a
/// cluster's extent along the path, not the points' spread across it, so the
/// box is the corridor's there: centred on the centreline (UgvPlan::
/// centreline_m) at the middle of the cluster's arc extent (at least 0.2 m
/// long), 2 x corridor.lateral_half_width_m wide, from min_height_above_path_m
/// to max_height_above_path_m above the floor, its x axis along the centreline
/// and its z axis `up` (the LiDAR frame's up, as for the path). Confidence 1
/// (points inside the box; no classifier). Clusters beyond the centreline's
/// end, and every cluster when the centreline is empty (a stopped plan), are
/// left out: without the centreline there is nowhere to place them.
msg::Detections make_ugv_detections(const UgvPlan& plan, const msg::Header& header, const Eigen::Vector3d& up,
                                    const ObstacleDetectionParams& corridor);

}  // namespace flisp::ugv

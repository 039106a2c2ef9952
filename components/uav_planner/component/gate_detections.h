// The UAV planner's sluice-gate lintels as flisp::msg::Detections, for the
// operator's monitor (output `detections` of uav/flisp_planner).
#pragma once

#include "components/uav_planner/uav_planner.h"
#include "flisp/msg/detections.h"
#include "flisp/msg/header.h"

namespace flisp::uav {

/// One DETECTION_GATE when the gate stage found lintel points in this cloud
/// (UavPlan::lintel_points_m; the ones a LintelMemory recalled from earlier
/// clouds are not counted again): the axis-aligned box, in the LiDAR frame, of
/// those points (each side at least 0.1 m), with the lowest lintel height
/// above the floor in its label. Confidence 1 (points found over the corridor;
/// no classifier). No lintel: no detections.
msg::Detections make_gate_detections(const UavPlan& plan, const msg::Header& header);

}  // namespace flisp::uav

// The messages the mission monitor reads, as the plain values its record takes.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/mission_monitor/planner_cycles.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/header.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"

namespace flisp::mission {

double seconds_of(const msg::Header& header);
CycleState cycle_state_of(msg::PlannerState state);
Eigen::Vector3d position_of(const msg::Odometry& odometry);
/// Norm of the twist's linear velocity [m/s].
double speed_of(const msg::Odometry& odometry);
/// Angle between the body's up axis and the frame's vertical [rad].
double tilt_of(const msg::Odometry& odometry);
/// The path's positions in its own frame.
std::vector<Eigen::Vector3d> points_of(const msg::Path& path);

}  // namespace flisp::mission

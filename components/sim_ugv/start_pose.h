// Where a world's start pose (station, lateral, heading relative to the
// centreline) puts a vehicle in plan view.
#pragma once

#include "components/sim_world/world_queries.h"

namespace flisp::sim {

struct PlanPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

PlanPose plan_pose_of(const WorldQueries& world, const StartPose& start);

}  // namespace flisp::sim

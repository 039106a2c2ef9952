// Where the UAV starts, from a world's tunnel coordinates (station, lateral,
// heading relative to the centreline, height above the floor).
#pragma once

#include <Eigen/Core>

#include "components/sim_world/world.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim {

struct WorldPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame [m]
  double yaw_rad = 0.0;
};

/// The world-frame pose of `start` in the world of `queries`.
WorldPose pose_of_start(const WorldQueries& queries, const StartPose& start);

}  // namespace flisp::sim

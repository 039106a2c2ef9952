// Where a person of the world file is at a time: walking back and forth along
// its line at constant speed, in station and lateral offset. Internal to the
// library (world_actors.cc, world_queries.cc).
#pragma once

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {

/// (station, lateral) of `person` at time t [s], starting at its first end at t = 0.
Eigen::Vector2d station_lateral_at(const Person& person, double t_s);

}  // namespace flisp::sim

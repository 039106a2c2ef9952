// The moving and dynamic parts of a world at a time: people as vertical
// cylinders in the world frame.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {

struct Cylinder {
  Eigen::Vector3d base;  ///< centre of the bottom disc, on the floor, world frame
  double radius_m = 0.25;
  double height_m = 1.8;
};

/// Every person of the world at simulation time t [s] (walking people move).
std::vector<Cylinder> people_at(const World& world, double t_s);

}  // namespace flisp::sim

// The true floor centreline ahead of the vehicle, for tests and benchmarks to
// compare planned paths with: points every `spacing_m` from the vehicle's
// station for `ahead_m` in the direction it faces, clipped at the tunnel's ends.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "components/sim_world/world_queries.h"

namespace flisp::sim {

struct CentrelinePoint {
  double station_m = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame, on the floor
  double yaw_rad = 0.0;                                ///< direction of travel in plan view
  double pitch_rad = 0.0;  ///< of the floor along it, nose-up negative (FLU)
};

/// `forward`: towards increasing station (else back towards the start).
std::vector<CentrelinePoint> centreline_ahead(const WorldQueries& world, double station_m,
                                              bool forward, double ahead_m, double spacing_m);

}  // namespace flisp::sim

// Worlds built in code for the sim_world tests.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim::test {

Segment straight(double length_m);
Segment arc(double radius_m, double angle_deg, bool left);
/// A tunnel of these segments with the default 13 m circular section.
World tunnel(std::vector<Segment> segments);
/// The point at a station and lateral offset, `height_m` above the floor centreline's level.
Eigen::Vector3d in_section(const WorldQueries& queries, double station_m, double lateral_m,
                           double height_m);

}  // namespace flisp::sim::test

// Sluice gates (paper IV-B and VI, "Sluice Gate Traversal"): the "dive and
// recovery" manoeuvre. A lintel is found in the corridor points as structure
// above the UAV's path that blocks it (within the corridor, closer above the path
// than r_safe) while leaving room below; the waypoints under it are lowered to the
// lintel less r_safe, and the descent before and the climb back after are limited
// to a slope, in whichever direction the path crosses the gate.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/uav_planner_params.h"

namespace flisp::uav {

struct GateDive {
  std::size_t lintel_points = 0;     ///< corridor points taken as a lintel
  /// Of them, points a LintelMemory recalled (lintel_memory.h) rather than the cloud's.
  std::size_t remembered_lintel_points = 0;
  std::size_t dived_waypoints = 0;   ///< waypoints lowered (descent, under, climb)
  double lowest_lintel_height_m = 0.0;  ///< above the floor; 0 when no lintel
  double lowest_waypoint_height_m = 0.0;  ///< above the floor, after the dive
  double first_station_m = 0.0;  ///< stations of the first and last lowered waypoint
  double last_station_m = 0.0;
};

/// Finds lintels among `corridor_points` over the path `waypoints` (one per
/// reference point, Gamma_initial) and lowers the waypoints under them in place.
/// A lintel is at least gate.lintel_min_height_m high, which validate() keeps
/// above min_flight_height_m + r_safe_m + dive_margin_m: the dive never goes below
/// the lowest flight height. A spot under a lintel that is itself within r_safe of
/// a point (a pillar rather than an opening) is not dived to; the optimiser then
/// handles it, and the final check blocks the path when nothing clears it.
///
/// `corridor_points` from index `first_remembered` on were recalled from a
/// LintelMemory, the ones before it are the cloud's; the cloud's own lintel
/// points go to `cloud_lintel` (cleared first), for the memory to keep.
void plan_gate_dive(const ReferencePaths& reference,
                    const std::vector<CorridorPoint>& corridor_points, std::size_t first_remembered,
                    const SafetyParams& safety, const GateParams& gate,
                    std::vector<Eigen::Vector3d>& waypoints, GateDive& out,
                    std::vector<Eigen::Vector3f>& cloud_lintel);

}  // namespace flisp::uav

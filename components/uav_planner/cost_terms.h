// The terms of the UAV optimiser's cost, eq. (27):
//   J(zeta) = alpha J1 + beta J2 - eta J3 + delta J4.
#pragma once

#include <Eigen/Core>

#include "components/uav_planner/uav_planner_params.h"

namespace flisp::uav {

/// Eq. (29), made exact for a segment: the distance from e to the segment a-b
/// (eq. (29) is the distance to the infinite line through a and b; beyond the
/// ends the nearer end point counts). a == b gives |e - a|.
double point_segment_distance(const Eigen::Vector3d& e, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b);

/// Eq. (30): (r - d)^2 when d < r, else 0; r is the corridor radius.
double safety_cost(double distance_m, double corridor_radius_m);

/// Eq. (31): the distance from zeta to the segment zeta_start-zeta_end.
double smoothness_cost(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                       const Eigen::Vector3d& end);

/// Eq. (32): (|start - end| - |zeta - end|) / |start - end|; 0 when start == end.
double progress_reward(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                       const Eigen::Vector3d& end);

/// Eq. (33): (zeta_z - start_z)^2, heights measured along `up` (unit).
double height_cost(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                   const Eigen::Vector3d& up);

/// Eq. (31)-(33) for the candidates of one waypoint, which share zeta_start and
/// zeta_end: what depends on those alone (the start-end segment, its length) is
/// computed once. Each method returns exactly what its free function above returns.
class NeighbourTerms {
 public:
  NeighbourTerms(const Eigen::Vector3d& start, const Eigen::Vector3d& end, const Eigen::Vector3d& up);
  double smoothness(const Eigen::Vector3d& zeta) const;  ///< smoothness_cost(zeta, start, end)
  double progress(const Eigen::Vector3d& zeta) const;    ///< progress_reward(zeta, start, end)
  double height(const Eigen::Vector3d& zeta) const;      ///< height_cost(zeta, start, up)

 private:
  Eigen::Vector3d start_, end_, up_, start_to_end_;
  double length_sq_, span_;
};

/// The four terms of one candidate.
struct CostTerms {
  double safety = 0.0;      ///< J1
  double smoothness = 0.0;  ///< J2
  double progress = 0.0;    ///< J3
  double height = 0.0;      ///< J4
};

/// Eq. (27).
double total_cost(const CostTerms& terms, const OptimizerParams& weights);

}  // namespace flisp::uav

// Eq. (25): the initial UAV path Gamma_initial. Each desired point p_i^h is kept
// when it lies inside the communication sphere of radius r around p_i^l, and is
// projected onto that sphere otherwise (paper IV-B, "Initial Path Planning").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/reference_paths.h"

namespace flisp::uav {

/// Eq. (25): gamma_i = p_h if |p_h - p_l| <= r, else p_l + r (p_h - p_l) / |p_h - p_l|.
Eigen::Vector3d project_into_sphere(const Eigen::Vector3d& desired, const Eigen::Vector3d& lowest,
                                    double radius_m);

/// Gamma_initial: eq. (25) at every reference point, radius comm_radius_m.
void initial_path(const ReferencePaths& reference, double comm_radius_m,
                  std::vector<Eigen::Vector3d>& out);

}  // namespace flisp::uav

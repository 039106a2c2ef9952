// Stage 4 of the FLISP UGV planner (paper section IV-A-1, eq. 9): the initial
// path P_initial as the midpoint of the fitted boundaries.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::ugv {

/// Eq. (9): (p_i^L + p_i^R) / 2 for each pair of boundary points (aligned frame,
/// (x, y) in metres). Throws std::invalid_argument when the edges differ in count
/// (fit_boundaries() always returns equal counts).
std::vector<Eigen::Vector2d> centreline(const std::vector<Eigen::Vector2d>& left,
                                        const std::vector<Eigen::Vector2d>& right);

}  // namespace flisp::ugv

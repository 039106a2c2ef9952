// Stage 4 of the FLISP UGV planner (paper section IV-A-1, eq. 9): the initial
// path P_initial as the midpoint of the fitted boundaries.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/curvature_fitting.h"

namespace flisp::ugv {

/// Eq. (9), the midpoint of the two boundaries, paired across the tunnel: each
/// boundary point moved radius_m along its wall's inward normal (the tunnel's axis
/// lies that far inside either wall at the band's height) is a centreline sample;
/// per bin, at the mean x of its two boundary points, the two walls' sample curves
/// are interpolated and averaged, weighted by the points' weights
/// (FittedBoundaries). For parallel walls along x this is (p^L + p^R) / 2 exactly;
/// in a bend the midpoint at equal x lies off the axis towards the inner wall (by
/// 0.4 m 40 m into a 60 m bend, 1.8 m at 50 m), the paired one does not. One
/// point per bin of the path (boundaries.path_points), x strictly increasing
/// (aligned frame, metres). Throws
/// std::invalid_argument when the edges differ in count (fit_boundaries() always
/// returns equal counts).
std::vector<Eigen::Vector2d> centreline(const FittedBoundaries& boundaries, double radius_m);

}  // namespace flisp::ugv

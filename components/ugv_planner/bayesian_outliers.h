// Stage 5 of the FLISP UGV planner (paper section IV-A-2, eq. 10-14, Algorithm 1):
// Bayesian outlier detection and correction of the initial path's lateral y.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// Eq. (10)-(11): the prediction y-hat_i of point i from its neighbours, the mean of
/// the forward extrapolation through i-2, i-1 and the backward one through i+2, i+1.
/// Precondition: 2 <= i and i + 2 < path.size(). Coincident x gives a zero slope.
double predict_from_neighbours(const std::vector<Eigen::Vector2d>& path, std::size_t i);

/// Eq. (13)-(14): P(S_o | eps), the posterior probability that an error eps (m) is
/// an outlier, for Gaussian errors of sigma_n (normal) and sigma_o (outlier) and
/// prior P(S_o). Computed in log space, so it is finite for any finite eps.
double outlier_posterior(double error_m, const OutlierParams& params);

/// Algorithm 1 on the path (aligned frame (x, y), x increasing).
///
/// Points i in [2, n-3] (the paper's [3, n-2] counted from 1) are tested: error
/// eps_i = y_i - y-hat_i (eq. 12), outlier when P(S_o | eps_i) > theta and
/// |eps_i| > min_error_m, corrected to (x_i, y-hat_i). Algorithm 1 visits the points in index
/// order, correcting in place; then a spike's predecessor, whose backward prediction goes through
/// the spike, is "corrected" towards it before the spike itself is reached (a 1 m spike turns into
/// two of 1 m). So the same test and correction are applied worst first: each round corrects the
/// outlier whose correction most reduces the squared errors of its neighbourhood (i-2 .. i+2), then
/// re-evaluates, until none is left. Paths shorter than min_path_points are returned unchanged
/// (skipped = true).
struct OutlierCorrection {
  std::vector<Eigen::Vector2d> path;    ///< P'_initial
  std::vector<std::size_t> corrected;   ///< indices corrected, in order of correction
  std::vector<double> first_posterior;  ///< P(S_o | eps_i) on the input; NaN where untested
  bool skipped = false;
  std::string reason;  ///< why skipped
};
OutlierCorrection correct_outliers(const std::vector<Eigen::Vector2d>& path,
                                   const OutlierParams& params);

}  // namespace flisp::ugv

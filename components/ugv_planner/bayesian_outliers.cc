#include "components/ugv_planner/bayesian_outliers.h"

#include <cmath>
#include <limits>

namespace flisp::ugv {

namespace {

double extrapolate(const Eigen::Vector2d& near, const Eigen::Vector2d& far, double x) {
  const double dx = near.x() - far.x();
  const double slope = std::abs(dx) > 1e-12 ? (near.y() - far.y()) / dx : 0.0;
  return near.y() + slope * (x - near.x());
}

double squared_error(const std::vector<Eigen::Vector2d>& path, std::size_t i) {
  const double e = path[i].y() - predict_from_neighbours(path, i);
  return e * e;
}

}  // namespace

double predict_from_neighbours(const std::vector<Eigen::Vector2d>& path, std::size_t i) {
  const double x = path[i].x();
  const double previous = extrapolate(path[i - 1], path[i - 2], x);  // Eq. (10a)
  const double next = extrapolate(path[i + 1], path[i + 2], x);      // Eq. (10b)
  return 0.5 * (previous + next);                                    // Eq. (11)
}

double outlier_posterior(double error_m, const OutlierParams& params) {
  // log p(eps | S) of eq. (13a)/(13b), without the common -log(sqrt(2 pi)).
  const double sn = params.sigma_normal_m;
  const double so = params.sigma_outlier_m;
  const double log_normal =
      -std::log(sn) - error_m * error_m / (2.0 * sn * sn) + std::log(1.0 - params.outlier_prior);
  const double log_outlier =
      -std::log(so) - error_m * error_m / (2.0 * so * so) + std::log(params.outlier_prior);
  return 1.0 / (1.0 + std::exp(log_normal - log_outlier));  // Eq. (14)
}

OutlierCorrection correct_outliers(const std::vector<Eigen::Vector2d>& input,
                                   const OutlierParams& params) {
  OutlierCorrection result;
  result.path = input;
  const std::size_t n = input.size();
  result.first_posterior.assign(n, std::numeric_limits<double>::quiet_NaN());
  if (n < params.min_path_points || n < 5) {
    result.skipped = true;
    result.reason = "path of " + std::to_string(n) + " points is shorter than the " +
                    std::to_string(params.min_path_points) + " outlier correction needs";
    return result;
  }
  std::vector<Eigen::Vector2d>& path = result.path;
  const std::size_t first = 2;
  const std::size_t last = n - 3;  // inclusive
  for (std::size_t i = first; i <= last; ++i) {
    result.first_posterior[i] =
        outlier_posterior(path[i].y() - predict_from_neighbours(path, i), params);
  }
  // Each round corrects one point, each point at most once (as in Algorithm 1's
  // single visit). A correction must explain more than the point's own error: the
  // squared errors of its neighbourhood must drop by more than eps_i^2, as they do
  // when the neighbours' predictions ran through a spike. A point beside a pattern
  // eq. (10)-(11) cannot explain (two equal spikes) is so left alone, not smeared.
  std::vector<bool> done(n, false);
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t best = n;
    double best_gain = 0.0;
    double best_prediction = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
      if (done[i]) continue;
      const double prediction = predict_from_neighbours(path, i);  // Eq. (10)-(11)
      const double error = path[i].y() - prediction;               // Eq. (12)
      if (std::abs(error) <= params.min_error_m) continue;
      if (outlier_posterior(error, params) <= params.posterior_threshold)
        continue;  // Eq. (13)-(14)
      // Gain: the drop of the squared errors of i's neighbourhood if i is corrected.
      const std::size_t lo = i >= first + 2 ? i - 2 : first;
      const std::size_t hi = std::min(last, i + 2);
      double before = 0.0;
      for (std::size_t k = lo; k <= hi; ++k) before += squared_error(path, k);
      const double original = path[i].y();
      path[i].y() = prediction;
      double after = 0.0;
      for (std::size_t k = lo; k <= hi; ++k) after += squared_error(path, k);
      path[i].y() = original;
      if (before - after > error * error && before - after > best_gain) {
        best_gain = before - after;
        best = i;
        best_prediction = prediction;
      }
    }
    if (best == n) break;
    path[best].y() = best_prediction;  // Algorithm 1: p_i <- (x_i, y-hat_i)
    done[best] = true;
    result.corrected.push_back(best);
  }
  return result;
}

}  // namespace flisp::ugv

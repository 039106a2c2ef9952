// Stage 5: Bayesian outlier detection and correction (eq. 10-14, Algorithm 1).
#include "components/ugv_planner/bayesian_outliers.h"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

// A curved path like a centreline in a bend: y = x^2 / 300 at bin centres.
std::vector<Eigen::Vector2d> curved_path(std::size_t n) {
  std::vector<Eigen::Vector2d> path;
  for (std::size_t j = 0; j < n; ++j) {
    const double x = 1.5 + 3.0 * j;
    path.emplace_back(x, x * x / 300.0);
  }
  return path;
}

double gaussian(double e, double sigma) {
  return std::exp(-e * e / (2 * sigma * sigma)) / (sigma * std::sqrt(2 * M_PI));
}

TEST_CASE("eq. (10)-(11): the prediction from both sides", "[outliers]") {
  std::vector<Eigen::Vector2d> line{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}};
  CHECK(predict_from_neighbours(line, 2) == Approx(3.0));
  line[2].y() = 10.0;  // the point itself is not used
  CHECK(predict_from_neighbours(line, 2) == Approx(3.0));
  // A kink: forward says 2 + 1 = 3, backward says 2 - 0 = 2.
  const std::vector<Eigen::Vector2d> kink{{0, 0}, {1, 1}, {2, 0}, {3, 2}, {4, 2}};
  CHECK(predict_from_neighbours(kink, 2) == Approx(0.5 * (2.0 + 2.0)));
  // Coincident x gives a zero slope, not a division by zero.
  const std::vector<Eigen::Vector2d> stacked{{1, 0}, {1, 1}, {2, 5}, {3, 2}, {3, 2}};
  CHECK(predict_from_neighbours(stacked, 2) == Approx(0.5 * (1.0 + 2.0)));
}

TEST_CASE("eq. (13)-(14): the posterior of an outlier", "[outliers]") {
  const OutlierParams p;  // prior 0.2, sigma_n 0.1 m, sigma_o 0.5 m
  for (const double e : {0.0, 0.05, 0.15, 0.3, -0.4}) {
    const double direct =
        gaussian(e, 0.5) * 0.2 / (gaussian(e, 0.1) * 0.8 + gaussian(e, 0.5) * 0.2);
    CHECK(outlier_posterior(e, p) == Approx(direct));
  }
  CHECK(outlier_posterior(0.0, p) == Approx(1.0 / 21.0));
  // Finite for errors whose likelihoods underflow.
  CHECK(outlier_posterior(1000.0, p) == Approx(1.0));
  // With these defaults the posterior passes 0.3 at |eps| = sqrt(ln(60 / 7) / 48) = 0.2116 m.
  CHECK(outlier_posterior(0.2110, p) < 0.3);
  CHECK(outlier_posterior(0.2121, p) > 0.3);
}

TEST_CASE("Algorithm 1: injected spikes are corrected, the rest is untouched", "[outliers]") {
  const auto truth = curved_path(17);
  auto path = truth;
  path[5].y() += 1.0;
  path[11].y() -= 0.6;
  const OutlierCorrection result = correct_outliers(path, OutlierParams{});
  CHECK_FALSE(result.skipped);
  REQUIRE(result.corrected.size() == 2);
  CHECK(result.corrected[0] == 5);  // the larger spike first
  CHECK(result.corrected[1] == 11);
  for (std::size_t j = 0; j < truth.size(); ++j) {
    INFO("point " << j);
    CHECK(result.path[j].x() == truth[j].x());
    if (j == 5 || j == 11) {
      // Corrected to the prediction: a linear extrapolation of a parabola, 2 dx^2/300 low.
      CHECK(result.path[j].y() == Approx(truth[j].y()).margin(0.07));
    } else {
      CHECK(result.path[j].y() == truth[j].y());
    }
  }
  CHECK(result.first_posterior[5] > 0.99);
  CHECK(std::isnan(result.first_posterior[0]));
  CHECK(std::isnan(result.first_posterior[16]));
}

TEST_CASE("Algorithm 1 in index order would smear a spike; worst first does not", "[outliers]") {
  const auto truth = curved_path(17);
  auto spiked = truth;
  spiked[8].y() += 1.0;
  // The literal in-place sweep: i = 2 .. n-3 in order.
  const OutlierParams params;
  auto in_order = spiked;
  for (std::size_t i = 2; i + 2 < in_order.size(); ++i) {
    const double prediction = predict_from_neighbours(in_order, i);
    const double error = in_order[i].y() - prediction;
    if (std::abs(error) > params.min_error_m &&
        outlier_posterior(error, params) > params.posterior_threshold) {
      in_order[i].y() = prediction;
    }
  }
  // Point 6's backward prediction runs through the spike: it is "corrected" 0.5 m
  // down, then 7 up, and 8 only part of the way.
  CHECK(std::abs(in_order[6].y() - truth[6].y()) > 0.3);
  CHECK(std::abs(in_order[7].y() - truth[7].y()) > 0.3);
  const OutlierCorrection result = correct_outliers(spiked, params);
  REQUIRE(result.corrected.size() == 1);
  CHECK(result.corrected[0] == 8);
  for (std::size_t j = 0; j < truth.size(); ++j)
    CHECK(result.path[j].y() == Approx(truth[j].y()).margin(0.07));
}

TEST_CASE("neighbouring spikes: reduced, never made worse", "[outliers]") {
  const auto truth = curved_path(17);
  auto worst_error = [&truth](const std::vector<Eigen::Vector2d>& path) {
    double worst = 0.0;
    for (std::size_t j = 0; j < truth.size(); ++j)
      worst = std::max(worst, std::abs(path[j].y() - truth[j].y()));
    return worst;
  };
  // Eq. (10)-(11) predict from two points on each side, so two neighbouring
  // outliers look partly like a plateau: the larger one is brought down to the
  // level of the smaller one, which then looks consistent.
  auto path = truth;
  path[7].y() += 1.2;
  path[8].y() += 0.4;
  OutlierCorrection result = correct_outliers(path, OutlierParams{});
  CHECK(worst_error(path) == Approx(1.2));
  CHECK(worst_error(result.path) < 0.45);

  // An equal pair is a plateau: its error is not reduced, and not increased.
  path = truth;
  path[7].y() += 0.8;
  path[8].y() += 0.8;
  result = correct_outliers(path, OutlierParams{});
  CHECK(worst_error(result.path) <= worst_error(path) + 1e-9);
}

TEST_CASE("noise below the outlier level is left alone; the ends are never tested", "[outliers]") {
  std::mt19937 random(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  auto path = curved_path(17);
  for (auto& p : path) p.y() += noise(random);
  OutlierCorrection result = correct_outliers(path, OutlierParams{});
  CHECK(result.corrected.empty());
  for (std::size_t j = 0; j < path.size(); ++j) CHECK(result.path[j] == path[j]);

  path = curved_path(17);
  path[1].y() += 2.0;   // index 1: outside [2, n-3]
  path[16].y() -= 2.0;  // the last point
  result = correct_outliers(path, OutlierParams{});
  CHECK(result.path[1].y() == path[1].y());
  CHECK(result.path[16].y() == path[16].y());
}

TEST_CASE("a path shorter than min_path_points is returned as it is", "[outliers]") {
  auto path = curved_path(9);
  path[4].y() += 3.0;
  const OutlierCorrection result = correct_outliers(path, OutlierParams{});
  CHECK(result.skipped);
  CHECK(result.reason == "path of 9 points is shorter than the 10 outlier correction needs");
  CHECK(result.path[4].y() == path[4].y());
  CHECK(correct_outliers({}, OutlierParams{}).skipped);
}

}  // namespace
}  // namespace flisp::ugv

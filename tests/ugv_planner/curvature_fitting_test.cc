// Stage 3: slope-sequence variance (eq. 6-7), straight/curved classification and
// the multi-level fit (eq. 8) that infers what the LiDAR does not see.
#include "components/ugv_planner/curvature_fitting.h"

#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

std::vector<Eigen::Vector2d> sampled(const std::function<double(double)>& f, std::size_t n,
                                     double dx) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(dx * i, f(dx * i));
  return points;
}

// Bins of 3 m up to 55 m whose edges follow left(x) and right(x) where measured(j).
BoundaryBins synthetic_bins(const std::function<double(double)>& left,
                            const std::function<double(double)>& right,
                            const std::function<bool(std::size_t)>& measured) {
  BoundaryBins bins;
  bins.step_m = 3.0;
  bins.band_min_z_m = 4.3;
  bins.band_max_z_m = 6.3;
  const std::size_t n = 19;
  bins.left.resize(n);
  bins.right.resize(n);
  bins.band_points.assign(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    if (!measured(j)) continue;
    const double x = bins.bin_centre_x_m(j);
    if (left) bins.left[j] = {true, x, left(x), 5.3};
    if (right) bins.right[j] = {true, x, right(x), 5.3};
  }
  bins.left_stop_bin = bins.right_stop_bin = n;
  return bins;
}

TEST_CASE("eq. (6)-(7): slope variance of a line and of a parabola", "[curvature]") {
  const CurvatureFitParams params;
  const SlopeVariance line =
      slope_variance(sampled([](double x) { return 2.0 + 0.1 * x; }, 16, 3.0), params);
  REQUIRE(line.valid);
  CHECK(line.spacing == 2);  // round(16 / 10)
  CHECK(line.slopes == 14);
  CHECK(line.mean == Approx(0.1));
  CHECK(line.variance == Approx(0.0).margin(1e-15));

  // y = x^2 / 200 at x = 3 i: k_i = (x_i + x_{i+2}) / 200 = 0.03 (i + 1), i = 0..13,
  // whose variance is 0.03^2 (14^2 - 1) / 12.
  const SlopeVariance parabola =
      slope_variance(sampled([](double x) { return x * x / 200.0; }, 16, 3.0), params);
  REQUIRE(parabola.valid);
  CHECK(parabola.variance == Approx(0.0009 * 195.0 / 12.0));
  CHECK(classify_segment(line, parabola, params) == SegmentShape::curved);
  CHECK(classify_segment(line, line, params) == SegmentShape::straight);

  // Too few points to say.
  const SlopeVariance few = slope_variance(sampled([](double x) { return x; }, 4, 3.0), params);
  CHECK_FALSE(few.valid);
  CHECK(classify_segment(few, few, params) == SegmentShape::straight);
  CHECK(classify_segment(few, parabola, params) == SegmentShape::curved);
}

TEST_CASE("eq. (8): a line for straight, a degree-2 polynomial (QR) for curved", "[curvature]") {
  const CurvatureFitParams params;
  const auto line_points = sampled([](double x) { return -6.5 + 0.02 * x; }, 10, 3.0);
  const EdgeModel line = fit_edge(line_points, SegmentShape::straight, params, 50.0);
  REQUIRE(line.valid);
  CHECK(line.degree == 1);
  CHECK(line.value_m(100.0) == Approx(-4.5));
  CHECK(line.slope(7.0) == Approx(0.02));
  CHECK(line.rms_m == Approx(0.0).margin(1e-12));

  const auto curve_points =
      sampled([](double x) { return 1.0 - 0.05 * x + x * x / 300.0; }, 8, 4.0);
  const EdgeModel curve = fit_edge(curve_points, SegmentShape::curved, params, 50.0);
  REQUIRE(curve.valid);
  CHECK(curve.degree == 2);
  CHECK(curve.value_m(55.0) == Approx(1.0 - 0.05 * 55.0 + 55.0 * 55.0 / 300.0));
  CHECK(curve.slope(20.0) == Approx(-0.05 + 40.0 / 300.0));

  CHECK_FALSE(
      fit_edge(sampled([](double x) { return x; }, 4, 3.0), SegmentShape::straight, params, 50.0)
          .valid);
  // All points at one x: rank deficient, not a model.
  std::vector<Eigen::Vector2d> stacked(6, Eigen::Vector2d(10.0, 1.0));
  CHECK_FALSE(fit_edge(stacked, SegmentShape::straight, params, 50.0).valid);
}

TEST_CASE("the fit bridges the near field and holes, to the horizon, both edges alike",
          "[curvature]") {
  const CurvatureFitParams params;
  // Measured from bin 4 (x > 12 m) only, with holes at bins 7, 8 and 11.
  const BoundaryBins bins =
      synthetic_bins([](double) { return 6.5; }, [](double) { return -6.5; },
                     [](std::size_t j) { return j >= 4 && j != 7 && j != 8 && j != 11; });
  const FittedBoundaries fit = fit_boundaries(bins, 13.0, params);
  REQUIRE(fit.valid);
  CHECK(fit.warning.empty());
  CHECK(fit.shape == SegmentShape::straight);
  CHECK(fit.path_points == 17);  // bin centres up to 49.5 m <= 50 m
  REQUIRE(fit.left.size() == 19);  // every bin, to pair the last path points
  REQUIRE(fit.right.size() == 19);
  for (std::size_t j = 0; j < fit.left.size(); ++j) {
    INFO("bin " << j);
    const bool measured = j >= 4 && j != 7 && j != 8 && j != 11;
    CHECK(fit.left_measured[j] == measured);
    CHECK(fit.left[j].x() == Approx(3.0 * j + 1.5));
    CHECK(fit.left[j].y() == Approx(6.5));
    CHECK(fit.right[j].y() == Approx(-6.5));
  }
  CHECK(fit.mean_separation_m == Approx(13.0));
}

TEST_CASE("a curved segment is extrapolated along its parabola", "[curvature]") {
  const CurvatureFitParams params;
  auto centre = [](double x) { return x * x / 300.0; };
  const BoundaryBins bins = synthetic_bins([&](double x) { return centre(x) + 6.5; },
                                           [&](double x) { return centre(x) - 6.5; },
                                           [](std::size_t j) { return j >= 4 && j <= 10; });
  const FittedBoundaries fit = fit_boundaries(bins, 13.0, params);
  REQUIRE(fit.valid);
  CHECK(fit.shape == SegmentShape::curved);
  CHECK(fit.left_model.degree == 2);
  // Beyond the measured run (bin 10, x = 31.5 m) along the edge's slope there and
  // the model's curvature; before it back to bin 0 likewise: exact on a parabola.
  const std::size_t last = fit.path_points - 1;
  CHECK(fit.left[last].y() == Approx(centre(49.5) + 6.5));
  CHECK(fit.right.front().y() == Approx(centre(1.5) - 6.5));
  // Weights fall with the distance from the measured run.
  CHECK(fit.left_weight[10] == 1.0);
  CHECK(fit.left_weight[12] < fit.left_weight[11]);
  CHECK(fit.left_weight[11] < 1.0);
}

TEST_CASE("a gap is bridged along the edge's own shape, not the model's bulge", "[curvature]") {
  // Straight for 20 m, then bending on a 60 m radius: one quadratic over all of it
  // bulges by decimetres over the straight part; the Hermite bridge from the walls
  // beside the LiDAR (bin 0, slope 0 in the aligned frame) to the first points in
  // view follows the straight.
  const CurvatureFitParams params;
  auto wall = [](double x) { return x < 20.0 ? 6.5 : 6.5 + (x - 20.0) * (x - 20.0) / 120.0; };
  const BoundaryBins bins = synthetic_bins(wall, [](double) { return -6.5; },
                                           [](std::size_t j) { return j == 0 || j >= 4; });
  const FittedBoundaries fit = fit_boundaries(bins, 13.0, params);
  REQUIRE(fit.valid);
  REQUIRE(fit.shape == SegmentShape::curved);
  for (std::size_t j = 1; j <= 3; ++j) {
    INFO("bin " << j);
    CHECK(fit.left[j].y() == Approx(6.5).margin(0.01));
    CHECK(std::abs(fit.left_model.value_m(fit.left[j].x()) - 6.5) > 0.02);  // the model bulges
  }
}

TEST_CASE("close neighbours in x give no slope of their own", "[curvature]") {
  // The last two points 4 cm apart in x and 5 cm in y (the extremes of two bins
  // either side of a bin boundary, with range noise): their slope is -1.25 and
  // would carry the edge 25 m sideways by the horizon; the edge's is about 0.
  const CurvatureFitParams params;
  BoundaryBins bins = synthetic_bins([](double) { return 6.5; }, [](double) { return -6.5; },
                                     [](std::size_t j) { return j >= 4 && j <= 10; });
  bins.left[9] = {true, 29.63, 6.5, 5.3};
  bins.left[10] = {true, 29.67, 6.45, 5.3};
  const FittedBoundaries fit = fit_boundaries(bins, 13.0, params);
  REQUIRE(fit.valid);
  for (std::size_t j = 11; j < fit.path_points; ++j) {
    INFO("bin " << j);
    CHECK(std::abs(fit.left[j].y() - 6.5) < 0.4);
  }
}

TEST_CASE("an edge without points is inferred from the other one", "[curvature]") {
  const CurvatureFitParams params;
  const BoundaryBins bins = synthetic_bins([](double x) { return 6.5 + 0.1 * x; }, nullptr,
                                           [](std::size_t j) { return j >= 4; });
  const FittedBoundaries fit = fit_boundaries(bins, 13.0, params);
  REQUIRE(fit.valid);
  CHECK(fit.right_from_opposite);
  CHECK_THAT(
      fit.warning,
      Catch::StartsWith("right boundary inferred from the left one and the tunnel diameter 13 m"));
  // Shifted by the diameter across the slope: 13 sqrt(1 + 0.1^2) in y.
  for (std::size_t j = 0; j < fit.right.size(); ++j) {
    CHECK(fit.right[j].y() == Approx(fit.left[j].y() - 13.0 * std::sqrt(1.01)));
    CHECK_FALSE(fit.right_measured[j]);
  }
  // Without a diameter it cannot be done.
  const FittedBoundaries unknown = fit_boundaries(bins, 0.0, params);
  CHECK_FALSE(unknown.valid);
  CHECK_THAT(unknown.reason, Catch::Contains("the tunnel diameter is unknown"));
}

TEST_CASE("no boundaries, and boundaries that do not fit the diameter", "[curvature]") {
  const CurvatureFitParams params;
  const BoundaryBins empty = synthetic_bins(nullptr, nullptr, [](std::size_t) { return false; });
  const FittedBoundaries none = fit_boundaries(empty, 13.0, params);
  CHECK_FALSE(none.valid);
  CHECK(none.reason ==
        "no tunnel boundaries ahead: the left edge has 0 continuous boundary points, the right 0 "
        "(need 5 in the "
        "band z in [4.3, 6.3] m)");

  const BoundaryBins narrow =
      synthetic_bins([](double) { return 3.0; }, [](double) { return -3.0; },
                     [](std::size_t j) { return j >= 4; });
  const FittedBoundaries fit = fit_boundaries(narrow, 13.0, params);
  REQUIRE(fit.valid);
  CHECK(fit.warning == "the boundaries are 6 m apart on average, the tunnel diameter is 13 m");
}

}  // namespace
}  // namespace flisp::ugv

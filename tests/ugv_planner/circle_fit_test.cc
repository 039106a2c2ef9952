// Stage 1's circle fits: the algebraic fit, the circles through given points, and
// the consensus fit that leaves out what is not wall.
#include "components/ugv_planner/circle_fit.h"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

// `n` points on the arc of (centre, radius) from angle a to b, with Gaussian noise.
std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& centre, double radius, double a, double b,
                                 std::size_t n, double noise_m, std::mt19937& random) {
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
    points.push_back(centre + (radius + noise(random)) * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  return points;
}

// The walls beside a LiDAR 1.1 m above the invert of a 13 m tunnel, as its crop
// sees them in the y-z plane: two arcs 33-56 degrees below the axis.
std::vector<Eigen::Vector2d> walls(std::mt19937& random, std::size_t per_wall = 300) {
  const Eigen::Vector2d axis(0.0, 5.4);
  std::vector<Eigen::Vector2d> points = arc(axis, 6.5, -0.98, -0.58, per_wall, 0.015, random);
  const auto left = arc(axis, 6.5, M_PI + 0.58, M_PI + 0.98, per_wall, 0.015, random);
  points.insert(points.end(), left.begin(), left.end());
  return points;
}

TEST_CASE("the algebraic fit and the circles through points", "[circle_fit]") {
  std::mt19937 random(1);
  const auto points = arc({1.0, 2.0}, 3.0, 0.0, 2.0, 50, 0.0, random);
  const Circle kasa = fit_circle(points);
  REQUIRE(kasa.ok);
  CHECK(kasa.centre.isApprox(Eigen::Vector2d(1.0, 2.0), 1e-9));
  CHECK(kasa.radius == Approx(3.0));
  CHECK(radial_rms_m(points, kasa) == Approx(0.0).margin(1e-9));
  // A mask selects points; fewer than three is no circle.
  std::vector<std::uint8_t> two(points.size(), 0);
  two[0] = two[1] = 1;
  CHECK_FALSE(fit_circle(points, two).ok);

  const Circle through = circle_through({4.0, 2.0}, {1.0, 5.0}, {-2.0, 2.0});
  REQUIRE(through.ok);
  CHECK(through.centre.isApprox(Eigen::Vector2d(1.0, 2.0), 1e-12));
  CHECK(through.radius == Approx(3.0));
  CHECK_FALSE(circle_through({0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}).ok);  // collinear

  const auto pair = circles_of_radius_through({-3.0, 0.0}, {3.0, 0.0}, 5.0);
  REQUIRE(pair.size() == 2);
  CHECK(pair[0].centre.isApprox(Eigen::Vector2d(0.0, 4.0)));
  CHECK(pair[1].centre.isApprox(Eigen::Vector2d(0.0, -4.0)));
  CHECK(circles_of_radius_through({-3.0, 0.0}, {3.0, 0.0}, 2.0).empty());  // too far apart

  std::vector<std::uint8_t> all(points.size(), 1);
  const Circle fixed = fit_circle_of_radius(points, all, Circle{true, {1.3, 1.7}, 3.0});
  REQUIRE(fixed.ok);
  INFO("centre " << fixed.centre.transpose());
  CHECK((fixed.centre - Eigen::Vector2d(1.0, 2.0)).norm() < 1e-6);
}

TEST_CASE("the consensus fit finds the walls among points that are not wall", "[circle_fit]") {
  std::mt19937 random(7);
  std::vector<Eigen::Vector2d> points = walls(random);
  // A gate face across the tunnel in the crop: a filled patch of the y-z plane,
  // 40 % of the points, inside the circle.
  std::uniform_real_distribution<double> lateral(2.5, 5.5), height(0.0, 1.5);
  for (int i = 0; i < 400; ++i) {
    const double y = lateral(random);
    points.emplace_back(i % 2 == 0 ? y : -y, height(random));
  }
  const Circle plain = fit_circle(points);
  REQUIRE(plain.ok);
  CHECK(radial_rms_m(points, plain) > 0.15);  // the plain fit fails the RMS check

  for (const double fixed : {0.0, 6.5}) {
    INFO("fixed radius " << fixed);
    ConsensusCircleParams params;
    params.fixed_radius_m = fixed;
    params.min_radius_m = 1.0;
    params.max_radius_m = 15.0;
    const ConsensusCircle fit = fit_circle_consensus(points, params);
    REQUIRE(fit.circle.ok);
    CHECK(fit.circle.centre.isApprox(Eigen::Vector2d(0.0, 5.4), 0.01));
    CHECK(fit.circle.radius == Approx(6.5).margin(0.03));
    CHECK(fit.rms_m < 0.03);
    CHECK(fit.inliers >= 600);
    CHECK(fit.inliers < 650);  // the gate face's points are left out, but for those at the wall
    CHECK(fit.inliers_low >= 300);  // both walls
    CHECK(fit.inliers_high >= 300);
    // Deterministic for a seed.
    const ConsensusCircle again = fit_circle_consensus(points, params);
    CHECK(again.circle.centre == fit.circle.centre);
  }
}

TEST_CASE("a circle through one wall and the clutter beside it loses to both walls",
          "[circle_fit]") {
  // Inside a gate's opening: the opening's sides (two vertical segments at |y| =
  // 2.5 m, many points) and a little of the tunnel's walls beyond it: a circle of
  // the tunnel's radius through one side and the floor clutter holds more points,
  // but only on one side of its centre.
  std::mt19937 random(3);
  std::vector<Eigen::Vector2d> points = walls(random, 120);
  std::uniform_real_distribution<double> height(0.0, 0.75);
  for (int i = 0; i < 700; ++i) points.emplace_back(i % 2 == 0 ? 2.5 : -2.5, height(random));
  ConsensusCircleParams params;
  params.fixed_radius_m = 6.5;
  params.samples = 128;
  const ConsensusCircle fit = fit_circle_consensus(points, params);
  REQUIRE(fit.circle.ok);
  CHECK(fit.circle.centre.isApprox(Eigen::Vector2d(0.0, 5.4), 0.02));
  CHECK(fit.inliers_low >= 100);
  CHECK(fit.inliers_high >= 100);
}

TEST_CASE("no candidate: no circle", "[circle_fit]") {
  ConsensusCircleParams params;
  params.min_radius_m = 1.0;
  params.max_radius_m = 15.0;
  CHECK_FALSE(fit_circle_consensus({{0.0, 0.0}, {1.0, 1.0}}, params).circle.ok);
  // Collinear points: no circle through any three, none contains the origin.
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(static_cast<double>(i), 1.0);
  CHECK_FALSE(fit_circle_consensus(line, params).circle.ok);
}

}  // namespace
}  // namespace flisp::ugv

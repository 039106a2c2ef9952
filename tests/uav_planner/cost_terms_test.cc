// The terms of eq. (27)-(33) against hand-computed values (cost_terms.h).
#include <catch2/catch.hpp>

#include <cstdlib>

#include "components/uav_planner/cost_terms.h"

namespace flisp::uav::test {
namespace {

TEST_CASE("eq. (29): distance to a segment, clamped at its ends", "[uav_planner]") {
  const Eigen::Vector3d a(0, 0, 0), b(4, 0, 0);
  CHECK(point_segment_distance({2, 3, 4}, a, b) == Approx(5.0));     // beside: |(0,3,4)|
  CHECK(point_segment_distance({7, 4, 0}, a, b) == Approx(5.0));     // past b: |(3,4,0)|
  CHECK(point_segment_distance({-3, 0, 4}, a, b) == Approx(5.0));    // before a
  CHECK(point_segment_distance({1, 1, 0}, a, a) == Approx(std::sqrt(2.0)));  // degenerate
}

TEST_CASE("eq. (30): quadratic inside the corridor, zero outside", "[uav_planner]") {
  CHECK(safety_cost(0.2, 1.2) == Approx(1.0));
  CHECK(safety_cost(0.9, 1.2) == Approx(0.09));
  CHECK(safety_cost(1.2, 1.2) == 0.0);
  CHECK(safety_cost(5.0, 1.2) == 0.0);
  CHECK(safety_cost(INFINITY, 1.2) == 0.0);
}

TEST_CASE("eq. (31): smoothness is the distance from the start-end line", "[uav_planner]") {
  CHECK(smoothness_cost({1, 0.5, 0}, {0, 0, 0}, {2, 0, 0}) == Approx(0.5));
  CHECK(smoothness_cost({1, 0, 0}, {0, 0, 0}, {2, 0, 0}) == Approx(0.0));
}

TEST_CASE("eq. (32): progress is the fraction of the way to the end", "[uav_planner]") {
  const Eigen::Vector3d start(0, 0, 0), end(4, 0, 0);
  CHECK(progress_reward(start, start, end) == Approx(0.0));
  CHECK(progress_reward({3, 0, 0}, start, end) == Approx(0.75));
  CHECK(progress_reward(end, start, end) == Approx(1.0));
  CHECK(progress_reward({2, 3, 0}, start, end) == Approx((4.0 - std::sqrt(13.0)) / 4.0));
  CHECK(progress_reward({1, 1, 1}, start, start) == 0.0);
}

TEST_CASE("eq. (33): height consistency along up", "[uav_planner]") {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  CHECK(height_cost({5, 3, 2.5}, {0, 0, 2.0}, up) == Approx(0.25));
  CHECK(height_cost({5, 3, 2.0}, {0, 0, 2.0}, up) == 0.0);
  CHECK(height_cost({0, 1, 0}, {0, 0, 0}, Eigen::Vector3d::UnitY()) == Approx(1.0));
}

TEST_CASE("eq. (27): J = alpha J1 + beta J2 - eta J3 + delta J4", "[uav_planner]") {
  OptimizerParams w;
  w.alpha = 2.0;
  w.beta = 3.0;
  w.eta = 5.0;
  w.delta = 7.0;
  CostTerms t;
  t.safety = 1.0;
  t.smoothness = 10.0;
  t.progress = 100.0;
  t.height = 1000.0;
  CHECK(total_cost(t, w) == Approx(2.0 + 30.0 - 500.0 + 7000.0));
}

TEST_CASE("NeighbourTerms: the free functions' values exactly", "[uav_planner]") {
  std::srand(3);
  const auto any = [] { return -5.0 + 10.0 * std::rand() / RAND_MAX; };
  const Eigen::Vector3d up = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d start(any(), any(), any());
    const Eigen::Vector3d end = k % 10 == 0 ? start : Eigen::Vector3d(any(), any(), any());
    const NeighbourTerms terms(start, end, up);
    for (int c = 0; c < 5; ++c) {
      const Eigen::Vector3d zeta(any(), any(), any());
      CHECK(terms.smoothness(zeta) == smoothness_cost(zeta, start, end));
      CHECK(terms.progress(zeta) == progress_reward(zeta, start, end));
      CHECK(terms.height(zeta) == height_cost(zeta, start, up));
    }
  }
}

}  // namespace
}  // namespace flisp::uav::test

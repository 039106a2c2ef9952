// Removal of redundant collinear points: straight runs, corners, the tolerance guarantee
// on random paths (and the rules that break it), short and bad paths.
#include "components/ugv_planner/path_pruning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

using Path = std::vector<Eigen::Vector3d>;

// Distance from p to the segment a-b, and p's projection parameter on it.
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, double* t_out = nullptr) {
  const Eigen::Vector3d e = b - a;
  const double e2 = e.squaredNorm();
  const double t = e2 > 0.0 ? (p - a).dot(e) / e2 : 0.0;
  if (t_out) *t_out = t;
  return (p - a - std::clamp(t, 0.0, 1.0) * e).norm();
}

double polyline_distance(const Eigen::Vector3d& p, const Path& path) {
  if (path.size() == 1) return (p - path[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, segment_distance(p, path[i], path[i + 1]));
  return best;
}

// The property the header promises, checked directly: each removed point lies within
// the tolerance of the segment between its kept neighbours and projects inside it, and
// the whole input polyline (edges sampled) lies within the tolerance of the result.
void check_guarantee(const Path& path, const PathPruning& pruned, double tolerance_m) {
  REQUIRE(pruned.valid);
  REQUIRE(pruned.kept.size() == pruned.path_m.size());
  REQUIRE(pruned.kept.front() == 0);
  REQUIRE(pruned.kept.back() == path.size() - 1);
  constexpr double kRounding_m = 1e-9;
  for (std::size_t k = 0; k + 1 < pruned.kept.size(); ++k) {
    const std::size_t a = pruned.kept[k], b = pruned.kept[k + 1];
    REQUIRE(a < b);
    CHECK(pruned.path_m[k] == path[a]);
    for (std::size_t j = a + 1; j < b; ++j) {
      double t = 0.0;
      CHECK(segment_distance(path[j], path[a], path[b], &t) <= tolerance_m + kRounding_m);
      CHECK(t >= -kRounding_m);
      CHECK(t <= 1.0 + kRounding_m);
    }
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (double s : {0.0, 0.25, 0.5, 0.75}) {
      const Eigen::Vector3d p = path[i] + s * (path[i + 1] - path[i]);
      CHECK(polyline_distance(p, pruned.path_m) <= tolerance_m + kRounding_m);
    }
  }
}

// The prototype's rule with kept left and original right neighbours, without the run
// check: the rule that does NOT keep the guarantee.
std::vector<std::size_t> naive_kept_neighbour(const Path& path, double tolerance_m) {
  std::vector<std::size_t> kept{0};
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    double t = 0.0;
    const double d = segment_distance(path[i], path[kept.back()], path[i + 1], &t);
    if (!(d <= tolerance_m && t >= 0.0 && t <= 1.0)) kept.push_back(i);
  }
  kept.push_back(path.size() - 1);
  return kept;
}

TEST_CASE("a straight run keeps its two ends", "[path_pruning]") {
  Path line;
  for (int i = 0; i < 50; ++i) line.emplace_back(1.5 + i, 0.02 * i, -1.2 + 0.01 * i);
  PathPruning p = prune_collinear_points(line);
  CHECK(p.kept == std::vector<std::size_t>{0, 49});
  check_guarantee(line, p, 0.05);

  // 1 cm of seeded noise on a 50 m line: still a line
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  Path noisy = line;
  for (auto& q : noisy) q += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  p = prune_collinear_points(noisy);
  CHECK(p.kept == std::vector<std::size_t>{0, 49});
  check_guarantee(noisy, p, 0.05);
}

TEST_CASE("corners are kept, straight runs between them go", "[path_pruning]") {
  Path l_shape;
  for (int i = 0; i <= 10; ++i) l_shape.emplace_back(i, 0.0, 0.0);
  for (int i = 1; i <= 10; ++i) l_shape.emplace_back(10.0, i, 0.0);
  PathPruning p = prune_collinear_points(l_shape);
  CHECK(p.kept == std::vector<std::size_t>{0, 10, 20});
  check_guarantee(l_shape, p, 0.05);

  // a lateral step of 0.5 m (avoidance) keeps its four corners
  Path step;
  for (int i = 0; i < 30; ++i) step.emplace_back(i, i >= 10 && i < 20 ? 0.5 : 0.0, 0.0);
  p = prune_collinear_points(step);
  CHECK(p.kept == std::vector<std::size_t>{0, 9, 10, 19, 20, 29});
  check_guarantee(step, p, 0.05);

  // three points: the middle goes when within 5 cm, stays at 6 cm or projecting outside
  CHECK(prune_collinear_points({{0, 0, 0}, {1, 0.04, 0}, {2, 0, 0}}).kept.size() == 2);
  CHECK(prune_collinear_points({{0, 0, 0}, {1, 0.06, 0}, {2, 0, 0}}).kept.size() == 3);
  CHECK(prune_collinear_points({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}}).kept.size() == 3);  // back
  // duplicates go
  CHECK(prune_collinear_points({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}).kept.size() == 2);
  CHECK(prune_collinear_points({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}).kept.size() == 2);
  CHECK(prune_collinear_points({{1, 0, 0}, {1, 0, 0}, {1, 0, 0}}).kept.size() == 2);
}

TEST_CASE("the kept-neighbour rule alone breaks the tolerance; the run check keeps it",
          "[path_pruning]") {
  const Path path{{0, 0, 0}, {1, 0.07, 0}, {2, 0.049, 0}, {3, 0, 0}};
  // naive: both middle points go, (1, 0.07) ends 0.07 m from the segment (0,0)-(3,0)
  const auto naive = naive_kept_neighbour(path, 0.05);
  CHECK(naive == std::vector<std::size_t>{0, 3});
  CHECK(segment_distance(path[1], path[0], path[3]) == Approx(0.07));

  const PathPruning p = prune_collinear_points(path);
  CHECK(p.kept == std::vector<std::size_t>{0, 2, 3});
  check_guarantee(path, p, 0.05);

  // original neighbours: each point of a gentle arc (radius 150 m, 3 m apart) is within
  // 3 cm of its neighbours' chord, so that rule removes them all and the 48 m chord is
  // 1.9 m off the arc; the run check keeps about every other point
  Path arc;
  for (int i = 0; i < 17; ++i) {
    const double s = 3.0 * i;
    arc.emplace_back(150.0 * std::sin(s / 150.0), 150.0 * (1.0 - std::cos(s / 150.0)), 0.0);
  }
  for (std::size_t i = 1; i + 1 < arc.size(); ++i)
    CHECK(segment_distance(arc[i], arc[i - 1], arc[i + 1]) < 0.05);
  CHECK(segment_distance(arc[8], arc[0], arc[16]) > 1.8);
  const PathPruning a = prune_collinear_points(arc);
  check_guarantee(arc, a, 0.05);
  CHECK(a.kept.size() >= 8);
  CHECK(a.kept.size() <= 10);
}

TEST_CASE("the tolerance holds on random paths", "[path_pruning]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::size_t removed = 0, naive_violations = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(unit(rng) * 80.0);
    const double step = 0.05 + 3.0 * unit(rng);
    const double turn = 0.2 * unit(rng) * unit(rng);  // rad per step, mostly gentle
    const double jitter = 0.08 * unit(rng);
    const double tolerance = trial % 4 == 0 ? 0.2 * unit(rng) : 0.05;
    Path path;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double heading = 0.0, climb = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      path.push_back(p + jitter * Eigen::Vector3d(gauss(rng), gauss(rng), 0.3 * gauss(rng)));
      if (unit(rng) < 0.05) path.push_back(path.back());  // duplicates
      heading += turn * gauss(rng);
      climb = std::clamp(climb + 0.02 * gauss(rng), -0.1, 0.1);
      const double len = unit(rng) < 0.03 ? -0.5 * step : step;  // the odd step back
      p += len * Eigen::Vector3d(std::cos(heading), std::sin(heading), climb);
    }
    PathPruningParams params;
    params.collinear_tolerance_m = tolerance;
    const PathPruning pruned = prune_collinear_points(path, params);
    check_guarantee(path, pruned, tolerance);
    removed += path.size() - pruned.kept.size();

    const auto naive = naive_kept_neighbour(path, tolerance);
    for (std::size_t k = 0; k + 1 < naive.size(); ++k)
      for (std::size_t j = naive[k] + 1; j < naive[k + 1]; ++j)
        if (segment_distance(path[j], path[naive[k]], path[naive[k + 1]]) > tolerance + 1e-9)
          ++naive_violations;
  }
  CHECK(removed > 1000);         // the test is not vacuous
  CHECK(naive_violations > 10);  // and these paths do break the naive rule
}

TEST_CASE("paths of 0, 1 and 2 points are returned as they are", "[path_pruning]") {
  PathPruning p = prune_collinear_points({});
  CHECK(p.valid);
  CHECK(p.path_m.empty());
  CHECK(p.kept.empty());
  p = prune_collinear_points({{1, 2, 3}});
  CHECK(p.kept == std::vector<std::size_t>{0});
  CHECK(p.path_m == Path{{1, 2, 3}});
  p = prune_collinear_points({{1, 2, 3}, {1, 2, 3}});
  CHECK(p.kept == std::vector<std::size_t>{0, 1});
}

TEST_CASE("bad input is refused, not thrown", "[path_pruning]") {
  Path path{{0, 0, 0}, {1, std::numeric_limits<double>::quiet_NaN(), 0}, {2, 0, 0}};
  PathPruning p = prune_collinear_points(path);
  CHECK_FALSE(p.valid);
  CHECK(p.path_m.empty());
  CHECK_THAT(p.reason, Catch::StartsWith("path point 1 = (") && Catch::Contains("is not finite"));
  PathPruningParams bad;
  bad.collinear_tolerance_m = -0.05;
  p = prune_collinear_points({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, bad);
  CHECK_FALSE(p.valid);
  CHECK(p.reason == "parameters: path_pruning.collinear_tolerance_m = -0.05 is outside [0, 10] m");
}

TEST_CASE("PathPruningParams::validate", "[path_pruning][params]") {
  PathPruningParams p;
  CHECK(p.collinear_tolerance_m == 0.05);
  CHECK(p.validate().empty());
  p.collinear_tolerance_m = std::numeric_limits<double>::quiet_NaN();
  CHECK(p.validate() == "path_pruning.collinear_tolerance_m = nan is outside [0, 10] m");
  p.collinear_tolerance_m = 11.0;
  CHECK(p.validate() == "path_pruning.collinear_tolerance_m = 11 is outside [0, 10] m");
  p.collinear_tolerance_m = 0.0;
  CHECK(p.validate().empty());
}

}  // namespace
}  // namespace flisp::ugv

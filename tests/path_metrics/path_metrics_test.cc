// Path smoothness S and tortuosity τ (paper section VI-A) on paths whose
// answers are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/path_metrics/path_metrics.h"

namespace {

using flisp::metrics::path_length;
using flisp::metrics::path_smoothness;
using flisp::metrics::path_tortuosity;
using Path = std::vector<Eigen::Vector3d>;

// n + 1 points on a circular arc of radius r over `angle` radians.
Path arc(double r, double angle, int n) {
  Path path;
  for (int i = 0; i <= n; ++i) {
    const double a = angle * i / n;
    path.emplace_back(r * std::sin(a), r * (1.0 - std::cos(a)), 0.0);
  }
  return path;
}

}  // namespace

TEST_CASE("a straight path has S = 0 and tau = 1") {
  const Path straight{{0, 0, 0}, {1, 0, 0}, {2.5, 0, 0}, {10, 0, 0}};
  CHECK(path_smoothness(straight) == Approx(0.0).margin(1e-12));
  CHECK(path_tortuosity(straight) == Approx(1.0));
  CHECK(path_length(straight) == Approx(10.0));
}

TEST_CASE("an arc's smoothness is the angle it turns, whatever the sampling") {
  for (int n : {4, 16, 200}) {
    INFO(n << " segments");
    // The chords turn by angle/n at each of the n - 1 inner points.
    CHECK(path_smoothness(arc(20.0, M_PI / 2, n)) == Approx(M_PI / 2 * (n - 1) / n));
  }
  // Tortuosity of a quarter circle: arc length / chord = (pi/2) / sqrt(2) as n grows.
  CHECK(path_tortuosity(arc(20.0, M_PI / 2, 2000)) == Approx(M_PI / 2 / std::sqrt(2.0)).epsilon(1e-6));
}

TEST_CASE("a right-angle corner counts pi/2, a reversal pi, repeated points nothing") {
  CHECK(path_smoothness(Path{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}}) == Approx(M_PI / 2));
  CHECK(path_smoothness(Path{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}) == Approx(M_PI));
  CHECK(path_tortuosity(Path{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}) == Approx(2.0 / std::sqrt(2.0)));
}

TEST_CASE("degenerate paths: no turn, and no tortuosity without a horizon") {
  CHECK(path_smoothness(Path{}) == 0.0);
  CHECK(path_smoothness(Path{{1, 2, 3}}) == 0.0);
  CHECK(std::isnan(path_tortuosity(Path{{1, 2, 3}})));
  CHECK(std::isnan(path_tortuosity(Path{{0, 0, 0}, {1, 0, 0}, {0, 0, 0}})));
}

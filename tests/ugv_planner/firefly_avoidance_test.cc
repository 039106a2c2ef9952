// Stage 8's optimiser: eq. (17)-(20) and Algorithm 2 (firefly_avoidance.h).
#include "components/ugv_planner/firefly_avoidance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

// The points of a person's front half: offsets from centre - r to centre + r.
std::vector<double> person(double centre_m, double radius_m = 0.25, double step_m = 0.01) {
  std::vector<double> y;
  for (double v = centre_m - radius_m; v <= centre_m + radius_m + 1e-9; v += step_m) y.push_back(v);
  return y;
}

std::vector<double> join(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The brightest position on a fine grid over [-L, L] (optionally only clear ones).
LateralOptimum grid_maximum(const LateralCost& cost, bool clear_only, double step_m = 1e-4) {
  LateralOptimum best;
  for (double y = cost.lower_m(); y <= cost.upper_m(); y += step_m) {
    if (clear_only && cost.clearance_m(y) < cost.required_clearance_m()) continue;
    const double b = cost.brightness(y);
    if (!best.found || b > best.brightness) best = {true, y, b, cost.clearance_m(y)};
  }
  return best;
}

TEST_CASE("eq. 17-18: the searched interval", "[firefly]") {
  const FireflyParams p;
  CHECK(p.required_clearance_m() == Approx(0.9));
  // R = 6.5 m: eq. 17 allows |y| <= 6.5 - 0.9 = 5.6 m, eq. 18 |y| <= 0.35 * 6.5 = 2.275 m.
  const LateralCost wide({}, 6.5, p);
  CHECK(wide.limit_m() == Approx(2.275));
  CHECK(wide.lower_m() == Approx(-2.275));
  // R = 1.2 m: eq. 17 binds (1.2 - 0.9 = 0.3 < 0.42).
  CHECK(LateralCost({}, 1.2, p).limit_m() == Approx(0.3));
  // A vehicle plus margins wider than the tunnel: nothing to search.
  CHECK_FALSE(LateralCost({}, 0.8, p).has_interval());
  CHECK_FALSE(LateralCost({}, std::nan(""), p).has_interval());
  CHECK(run_firefly(LateralCost({0.0}, 0.8, p), p).stop == FireflyStop::no_interval);
  CHECK_FALSE(run_firefly(LateralCost({0.0}, 0.8, p), p).best.found);
}

TEST_CASE("eq. 19: brightness, the x5 for negative clearance, the dynamic tilt weight",
          "[firefly]") {
  const FireflyParams p;
  const LateralCost cost({0.0}, 6.5, p);
  const double L = 2.275;
  const auto tilt = [&](double y) { return 2.0 / (1.0 - (y / L) * (y / L)); };
  // y = 1: d = 1 - 0.9 = 0.1.
  CHECK(cost.brightness(1.0) ==
        Approx(0.1 - tilt(1.0) * std::pow(1.0 / 6.5, 2) - 0.5 * 1.0).epsilon(1e-12));
  // y = -0.5: d = 0.5 - 0.9 = -0.4, times 5.
  CHECK(cost.brightness(-0.5) ==
        Approx(-2.0 - tilt(0.5) * std::pow(0.5 / 6.5, 2) - 0.25).epsilon(1e-12));
  // The tilt weight: w_tilt at the centre, growing faster than linearly, infinite at L.
  CHECK(cost.tilt_weight(0.0) == 2.0);
  CHECK(cost.tilt_weight(0.7071 * L) == Approx(4.0).epsilon(1e-3));
  CHECK(cost.tilt_weight(0.95 * L) == Approx(2.0 / (1.0 - 0.9025)));
  CHECK(cost.tilt_weight(-0.95 * L) == cost.tilt_weight(0.95 * L));
  double previous_slope = 0.0;
  for (double y = 0.1; y < L; y += 0.1) {
    const double slope = cost.tilt_weight(y + 0.05) - cost.tilt_weight(y);
    CHECK(slope > previous_slope);  // convex: grows non-linearly toward the limit
    previous_slope = slope;
  }
  CHECK(std::isinf(cost.tilt_weight(L)));
  CHECK(cost.brightness(L) == -std::numeric_limits<double>::infinity());
  CHECK(cost.brightness(-3.0) == -std::numeric_limits<double>::infinity());
  // Without obstacle points d_obstacle is 0: the centre is brightest.
  const LateralCost empty({}, 6.5, p);
  CHECK(std::isinf(empty.clearance_m(0.3)));
  CHECK(empty.brightness(0.0) == 0.0);
  CHECK(empty.global_maximum().y_m == Approx(0.0).margin(1e-9));

  SECTION("with the prototype's constant weight the optimum runs to the limit; the barrier holds it back") {
    // One person on the axis: d grows by 1 per metre sideways, the centre term costs 0.5.
    const LateralCost person_cost(person(0.0), 6.5, p);
    const LateralOptimum best = person_cost.global_maximum();
    CHECK(std::abs(best.y_m) == Approx(1.5423).margin(1e-3));
    // A constant w_tilt = 2: I = 0.5 |y| - 2 (y/R)^2 + const rises up to |y| = 5.3 m > L.
    const auto constant = [](double y) { return 0.5 * y - 2.0 * std::pow(y / 6.5, 2); };
    CHECK(constant(2.27) > constant(1.54));
  }
}

TEST_CASE("d_obstacle by binary search equals the scan over all points", "[firefly]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::vector<double> points;
  for (int k = 0; k < 300; ++k) points.push_back(u(rng));
  points.push_back(std::nan(""));  // dropped
  const LateralCost cost(points, 6.5, {});
  CHECK(cost.offsets_m().size() == 300);
  for (int k = 0; k < 2000; ++k) {
    const double y = u(rng);
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) brute = std::min(brute, std::abs(y - points[i]));
    CHECK(cost.clearance_m(y) == brute);
  }
}

TEST_CASE("the exact maxima agree with a fine grid", "[firefly]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> centre(-3.0, 3.0);
  for (int trial = 0; trial < 40; ++trial) {
    INFO("trial " << trial);
    std::vector<double> y;
    const int people = 1 + trial % 4;
    for (int k = 0; k < people; ++k) y = join(y, person(centre(rng), 0.25, 0.05));
    const LateralCost cost(y, 6.5, {});
    const LateralOptimum exact = cost.global_maximum();
    const LateralOptimum grid = grid_maximum(cost, false);
    REQUIRE(exact.found);
    CHECK(exact.brightness >= grid.brightness - 1e-12);
    CHECK(exact.brightness <= grid.brightness + 1e-3);  // the grid is 0.1 mm, slopes <= ~6
    CHECK(cost.brightness(exact.y_m) == exact.brightness);
    const LateralOptimum clear = cost.best_clear_position();
    const LateralOptimum clear_grid = grid_maximum(cost, true);
    CHECK(clear.found == clear_grid.found);
    if (clear.found) {
      CHECK(clear.clearance_m >= cost.required_clearance_m() - 1e-9);
      CHECK(clear.brightness >= clear_grid.brightness - 1e-12);
    }
    const LateralOptimum widest = cost.widest_gap();
    double widest_grid = 0.0;
    for (double v = cost.lower_m(); v <= cost.upper_m(); v += 1e-4)
      widest_grid = std::max(widest_grid, cost.clearance_m(v));
    CHECK(widest.clearance_m >= widest_grid - 1e-12);
    CHECK(widest.clearance_m <= widest_grid + 1e-4);
  }
}

TEST_CASE("Alg. 2: one person on the axis is passed with W_v/2 + M_s of clearance", "[firefly]") {
  const FireflyParams p;
  const LateralCost cost(person(0.0), 6.5, p);
  const FireflyResult r = run_firefly(cost, p);
  REQUIRE(r.best.found);
  CHECK(r.best.clearance_m >= 0.9);
  CHECK(std::abs(r.best.y_m) >= 0.25 + 0.9);
  CHECK(std::abs(r.best.y_m) <= cost.limit_m());
  CHECK(r.best.brightness >= r.maximum_brightness - p.convergence_tolerance);
  CHECK(r.best.brightness == cost.brightness(r.best.y_m));
}

TEST_CASE("Alg. 2: a person off the axis is passed on the wider side", "[firefly]") {
  for (const double centre : {0.3, 0.8, -0.5}) {
    INFO("person at " << centre);
    const LateralCost cost(person(centre), 6.5, {});
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      FireflyParams p;
      p.seed = seed;
      const FireflyResult r = run_firefly(cost, p);
      CHECK(r.best.clearance_m >= 0.9);
      CHECK(r.best.y_m * centre < 0.0);  // the other side of the axis
    }
  }
}

TEST_CASE("Alg. 2: several people: the gap that fits, or none", "[firefly]") {
  SECTION("a gap between two people wide enough for W_v + 2 M_s") {
    // Surfaces at -1.0 and +1.25: the gap's centre 0.125 m has 1.125 m >= 0.9 m.
    const LateralCost cost(join(join(person(-1.25), person(1.5)), person(-2.8)), 6.5, {});
    const FireflyResult r = run_firefly(cost, {});
    CHECK(r.best.clearance_m >= 0.9);
    CHECK(r.best.y_m > -1.0 + 0.9);
    CHECK(r.best.y_m < 1.25 - 0.9);
  }
  SECTION("every gap too narrow: no clear position; the widest gap is reported") {
    std::vector<double> y;
    for (const double c : {-2.6, -1.3, 0.0, 1.3, 2.6}) y = join(y, person(c));
    const LateralCost cost(y, 6.5, {});
    CHECK_FALSE(cost.best_clear_position().found);
    const LateralOptimum widest = cost.widest_gap();
    // Surfaces 0.8 m apart: 0.4 m at the gaps' centres (the limits 2.275 m are nearer).
    CHECK(widest.clearance_m == Approx(0.4).margin(1e-9));
    CHECK(widest.clearance_m < 0.9);
  }
}

TEST_CASE("Alg. 2 never leaves eq. 17-18, whatever the random step", "[firefly]") {
  const LateralCost cost(person(0.4), 6.5, {});
  for (const double fraction : {0.2, 1.0, 5.0}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      FireflyParams p;
      p.random_step_fraction = fraction;
      p.convergence_tolerance = 0.0;  // all T iterations
      p.iterations = 30;
      p.seed = seed;
      const FireflyResult r = run_firefly(cost, p);
      CHECK(r.stop == FireflyStop::iteration_limit);
      CHECK(r.iterations == 30);
      CHECK(r.best.y_m >= cost.lower_m());
      CHECK(r.best.y_m <= cost.upper_m());
      CHECK(std::abs(r.best.y_m) / 6.5 <= 0.35);  // eq. 18
      CHECK(std::isfinite(r.best.brightness));
    }
  }
}

TEST_CASE("the dynamic tilt weight prefers the smaller |y| among equal clearances", "[firefly]") {
  // Points at -4, -0.5 and 3: the gaps' centres -2.25 and 1.25 both have 1.75 m.
  const LateralCost cost({-4.0, -0.5, 3.0}, 6.5, {});
  CHECK(cost.clearance_m(-2.25) == Approx(cost.clearance_m(1.25)));
  CHECK(cost.brightness(1.25) > cost.brightness(-2.25));
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    FireflyParams p;
    p.seed = seed;
    const FireflyResult r = run_firefly(cost, p);
    CHECK(r.best.y_m > 0.0);
    CHECK(r.best.y_m == Approx(1.25).margin(0.15));
  }
}

TEST_CASE("Alg. 2 is deterministic for a seed; seeds agree on a clear case", "[firefly]") {
  const LateralCost cost(join(person(0.5), person(-2.6)), 6.5, {});
  FireflyParams p;
  p.seed = 42;
  const FireflyResult a = run_firefly(cost, p);
  const FireflyResult b = run_firefly(cost, p);
  CHECK(a.best.y_m == b.best.y_m);  // bit for bit
  CHECK(a.iterations == b.iterations);
  CHECK(a.moves == b.moves);
  p.convergence_tolerance = 0.0;
  const FireflyResult c = run_firefly(cost, p);
  const FireflyResult d = run_firefly(cost, p);
  CHECK(c.best.y_m == d.best.y_m);
  CHECK(c.moves == d.moves);
  CHECK(c.moves > 0);
  const double exact = cost.global_maximum().y_m;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    p.seed = seed;
    p.convergence_tolerance = 0.01;
    const FireflyResult r = run_firefly(cost, p);
    CHECK(r.best.y_m * exact > 0.0);  // same side
    CHECK(r.best.y_m == Approx(exact).margin(0.15));
    CHECK(r.best.clearance_m >= 0.9);
  }
}

TEST_CASE("Alg. 2's early stops", "[firefly]") {
  const LateralCost cost(person(0.2), 6.5, {});
  FireflyParams p;
  const FireflyResult quick = run_firefly(cost, p);
  CHECK(quick.stop == FireflyStop::converged);
  CHECK(quick.iterations < p.iterations);
  CHECK(quick.best.brightness >= quick.maximum_brightness - p.convergence_tolerance);
  p.convergence_tolerance = 0.0;
  const FireflyResult full = run_firefly(cost, p);
  CHECK(full.stop == FireflyStop::iteration_limit);
  CHECK(full.iterations == 80);
  CHECK(full.best.brightness >= quick.best.brightness - p.convergence_tolerance);

  SECTION("a swarm of equally bright fireflies is a fixed point") {
    // No obstacle and no penalties: I = 0 everywhere, no firefly is brighter than another.
    FireflyParams flat;
    flat.tilt_weight = 0.0;
    flat.centre_weight_per_m = 0.0;
    flat.convergence_tolerance = 0.0;
    flat.init_jitter_fraction = 0.0;  // none on the limits, where I = -inf
    const FireflyResult r = run_firefly(LateralCost({}, 6.5, flat), flat);
    CHECK(r.stop == FireflyStop::fixed_point);
    CHECK(r.iterations == 1);
    CHECK(r.moves == 0);
    CHECK(r.best.brightness == 0.0);
  }
}

TEST_CASE("parameters are validated with the field, value and range", "[firefly]") {
  FireflyParams p;
  CHECK(p.validate().empty());
  p.fireflies = 65;
  CHECK(p.validate() == "firefly.fireflies = 65 is outside [2, 64]");
  p = {};
  p.beta0 = -1.0;
  CHECK(p.validate() == "firefly.beta0 = -1 is outside (0, 100]");
  p = {};
  p.vehicle_width_m = std::nan("");
  CHECK(p.validate() == "firefly.vehicle_width_m = nan is outside (0, 20] m");
  p = {};
  p.alpha_decay = 1.5;
  CHECK_FALSE(p.validate().empty());
  p = {};
  p.max_inclination = 0.0;
  CHECK_FALSE(p.validate().empty());
  // run_firefly refuses them quietly.
  p = {};
  p.iterations = 0;
  CHECK_FALSE(run_firefly(LateralCost({0.0}, 6.5, {}), p).best.found);
}

// Timing; hidden: run with `ugv_firefly_avoidance_test "[.timing]"`.
TEST_CASE("timing of Alg. 2 per cluster", "[.timing]") {
  struct Case {
    const char* name;
    std::vector<double> y;
  };
  const std::vector<Case> cases = {
      {"one person on the axis", person(0.0, 0.25, 0.002)},
      {"one person off the axis", person(0.8, 0.25, 0.002)},
      {"gap between two people (kink)", join(person(-1.5, 0.25, 0.002), person(1.8, 0.25, 0.002))},
      {"three people", join(join(person(-0.25, 0.25, 0.002), person(2.45, 0.25, 0.002)),
                            person(-2.15, 0.25, 0.002))}};
  for (const Case& c : cases) {
    for (const double tolerance : {0.01, 0.0}) {
      std::vector<double> ms;
      std::size_t iterations = 0;
      for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        FireflyParams p;
        p.seed = seed;
        p.convergence_tolerance = tolerance;
        const auto start = std::chrono::steady_clock::now();
        const LateralCost cost(c.y, 6.5, p);
        const FireflyResult r = run_firefly(cost, p);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        iterations += r.iterations;
      }
      std::sort(ms.begin(), ms.end());
      WARN(c.name << " (" << c.y.size() << " points), tolerance " << tolerance << ": median "
                  << ms[150] << " ms, p99 " << ms[297] << " ms, mean iterations "
                  << static_cast<double>(iterations) / 300.0);
    }
  }
}

}  // namespace
}  // namespace flisp::ugv

// The centreline chain: lengths, continuity and plan-view projection (locate).
#include "components/sim_world/centreline.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "components/sim_world/world_queries.h"
#include "tests/sim_world/test_worlds.h"

namespace flisp::sim {
namespace {

using test::arc;
using test::straight;

constexpr double kPi = 3.14159265358979323846;

TEST_CASE("arcs end where geometry says", "[centreline]") {
  const Centreline left({arc(50.0, 90.0, true)}, 0.0);
  CHECK(left.length_m() == Approx(25.0 * kPi));
  CHECK(left.plan_point(left.length_m()).isApprox(Eigen::Vector2d(50.0, 50.0), 1e-12));
  CHECK(left.heading_rad(left.length_m()) == Approx(0.5 * kPi));
  const Centreline right({arc(50.0, 90.0, false)}, 0.0);
  CHECK(right.plan_point(right.length_m()).isApprox(Eigen::Vector2d(50.0, -50.0), 1e-12));
  CHECK(right.heading_rad(right.length_m()) == Approx(-0.5 * kPi));
  // An S: left then right brings the heading back.
  const Centreline s_curve({arc(50.0, 90.0, true), arc(50.0, 90.0, false)}, 0.0);
  CHECK(s_curve.plan_point(s_curve.length_m()).isApprox(Eigen::Vector2d(100.0, 100.0), 1e-12));
  CHECK(s_curve.heading_rad(s_curve.length_m()) == Approx(0.0).margin(1e-12));
  CHECK(s_curve.curvature(10.0) == Approx(1.0 / 50.0));
  CHECK(s_curve.curvature(s_curve.length_m() - 10.0) == Approx(-1.0 / 50.0));
}

TEST_CASE("a chain of arcs is continuous and as long as it says", "[centreline]") {
  const std::vector<Segment> chain{straight(20.0), arc(40.0, 60.0, true), arc(80.0, 45.0, false),
                                   straight(5.0), arc(13.0, 200.0, true), arc(100.0, 10.0, false)};
  const Centreline centreline(chain, 0.02);
  double boundary = 0.0;
  for (const Segment& segment : chain) {
    boundary += segment.length_m;
    INFO("segment end at " << boundary);
    const double eps = 1e-7;
    CHECK((centreline.plan_point(boundary - eps) - centreline.plan_point(boundary + eps)).norm() <
          1e-6);
    CHECK(std::abs(centreline.heading_rad(boundary - eps) - centreline.heading_rad(boundary + eps)) <
          1e-6);
  }
  CHECK(centreline.length_m() == Approx(boundary));
  // The polyline through closely spaced points is as long as the chain.
  double walked = 0.0;
  const int n = 20000;
  for (int i = 1; i <= n; ++i) {
    walked += (centreline.plan_point(boundary * i / n) - centreline.plan_point(boundary * (i - 1) / n))
                  .norm();
  }
  CHECK(walked == Approx(boundary).epsilon(1e-6));
  // The tangent is the derivative of the position.
  for (double s : {10.0, 40.0, 100.0, 150.0}) {
    const Eigen::Vector2d numeric =
        (centreline.plan_point(s + 1e-5) - centreline.plan_point(s - 1e-5)) / 2e-5;
    CHECK(numeric.isApprox(centreline.plan_tangent(s), 1e-6));
  }
  CHECK(centreline.to_world(100.0, 0.0, 0.0).z() == Approx(2.0));
}

TEST_CASE("locate round-trips station and lateral offset on straights and arcs", "[centreline]") {
  const World world = test::tunnel({straight(30.0), arc(40.0, 70.0, true), straight(10.0),
                                    arc(60.0, 120.0, false), arc(25.0, 30.0, true)});
  const WorldQueries queries(world);
  const Centreline centreline(world.segments, world.slope);
  const double length = world.end_station_m();
  for (double s = -5.0; s <= length + 5.0; s += 1.7) {
    for (double l = -6.4; l <= 6.4; l += 0.8) {
      INFO("s " << s << " l " << l);
      const Eigen::Vector3d p = centreline.to_world(s, l, 3.0);
      const TunnelCoordinates at = queries.locate(p);
      CHECK(at.station_m == Approx(s).margin(1e-9));
      CHECK(at.lateral_m == Approx(l).margin(1e-9));
      CHECK(std::remainder(at.heading_rad - centreline.heading_rad(s), 2.0 * kPi) ==
            Approx(0.0).margin(1e-9));
    }
  }
}

TEST_CASE("centreline point and tangent of the queries", "[centreline]") {
  World world = test::tunnel({arc(50.0, 90.0, false)});
  world.slope = -0.01;
  const WorldQueries queries(world);
  const double end = world.end_station_m();
  CHECK(queries.centreline_point(end).isApprox(Eigen::Vector3d(50.0, -50.0, -0.01 * end), 1e-12));
  CHECK(queries.centreline_tangent(end).isApprox(Eigen::Vector3d(0.0, -1.0, 0.0), 1e-12));
  CHECK(queries.centreline_tangent(-3.0).isApprox(Eigen::Vector3d(1.0, 0.0, 0.0)));
}

}  // namespace
}  // namespace flisp::sim

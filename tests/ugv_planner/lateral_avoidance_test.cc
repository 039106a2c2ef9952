// Stage 8 end to end (lateral_avoidance.h): stage 7 on analytic OS1-64 scans with people,
// then the firefly avoidance, smoothing and lifting onto the floor.
#include "components/ugv_planner/lateral_avoidance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

std::vector<Eigen::Vector3d> straight_path(double step_m = 3.0) {
  std::vector<Eigen::Vector3d> path;
  for (double x = 1.5; x <= 49.5 + 1e-9; x += step_m) path.emplace_back(x, 0.0, -1.2);
  return path;
}

struct Run {
  test::TunnelScanSpec spec;
  test::TunnelScan scan;
  std::vector<Eigen::Vector3d> path;
  ObstacleDetection detection;
  LateralAvoidance result;
};

Run run(const test::TunnelScanSpec& spec, const LateralAvoidanceParams& params = {},
        double step_m = 3.0) {
  Run r;
  r.spec = spec;
  r.scan = test::make_tunnel_scan(spec);
  r.path = straight_path(step_m);
  r.detection = detect_obstacles(r.scan.view(), r.path, {});
  const double d = spec.radius_m - spec.flat_floor_height_m;
  r.result = avoid_obstacles(r.scan.view(), r.path, Eigen::Vector3d::UnitZ(), r.detection,
                             {spec.radius_m, d, 0.0}, params);
  return r;
}

// Lateral clearance of the avoided path (x = arc + 1.5 here) from a person's surface:
// the path's offset anywhere within `reach` of the person's x, against its radius.
double clearance_from(const LateralAvoidance& a, const test::Person& p, double reach) {
  double worst = std::numeric_limits<double>::infinity();
  for (double x = p.x_m - p.radius_m - reach; x <= p.x_m + p.radius_m + reach; x += 0.01) {
    // Interpolate the path's y at x.
    for (std::size_t i = 0; i + 1 < a.path_m.size(); ++i) {
      if (x < a.path_m[i].x() || x > a.path_m[i + 1].x()) continue;
      const double f = (x - a.path_m[i].x()) / (a.path_m[i + 1].x() - a.path_m[i].x());
      const double y = a.path_m[i].y() + f * (a.path_m[i + 1].y() - a.path_m[i].y());
      worst = std::min(worst, std::abs(y - p.y_m) - p.radius_m);
    }
  }
  return worst;
}

TEST_CASE("no obstacles: the path is unchanged", "[avoidance]") {
  const Run r = run({});
  CHECK(r.result.status == AvoidanceStatus::no_obstacles);
  CHECK(r.result.path_m == r.path);
  CHECK(r.result.clusters.empty());
  for (const double o : r.result.offsets_m) CHECK(o == 0.0);
  SECTION("a person beside the corridor is not stage 7's obstacle: still unchanged") {
    test::TunnelScanSpec spec;
    spec.people.push_back({12.0, 1.5});
    const Run beside = run(spec);
    CHECK(beside.result.status == AvoidanceStatus::no_obstacles);
    CHECK(beside.result.path_m == beside.path);
  }
}

TEST_CASE("one person on the centreline: passed at W_v/2 + M_s", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.0});
  const LateralAvoidanceParams params;
  const Run r = run(spec, params);
  REQUIRE(r.result.status == AvoidanceStatus::ok);
  INFO(r.result.reason);
  REQUIRE(r.result.clusters.size() == 1);
  const AvoidedCluster& c = r.result.clusters[0];
  CHECK(c.clearance_m >= 0.9);
  CHECK(std::abs(c.offset_m) >= 0.25 + 0.9);
  CHECK(std::abs(c.offset_m) <= 0.35 * 6.5);  // eq. 18
  CHECK(c.obstacle_start_m >= 12.0 - 0.26 - 1.5);
  CHECK(c.obstacle_end_m <= 12.0 + 0.26 - 1.5);
  CHECK(c.stretch_start_m == Approx(c.obstacle_start_m - 0.9));
  CHECK(c.obstacle_points > 20);
  CHECK(r.result.min_clearance_m >= 0.9);
  CHECK(clearance_from(r.result, spec.people[0], params.reach_m()) >= 0.9 - 1e-6);
  // The moved points stand on the floor at their offset, moved horizontally.
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    const double o = r.result.offsets_m[i];
    CHECK(r.result.path_m[i].x() == Approx(r.path[i].x()));
    CHECK(r.result.path_m[i].y() == Approx(o).margin(1e-12));
    const double floor_z = test::floor_height_m(spec, o) - test::floor_height_m(spec, 0.0) - 1.2;
    CHECK(r.result.path_m[i].z() == Approx(floor_z).margin(1e-9));
  }
  // Points far from the person are untouched.
  CHECK(r.result.offsets_m[0] == 0.0);
  CHECK(r.result.offsets_m.back() == 0.0);
}

TEST_CASE("a person off the centre: the path takes the wider side", "[avoidance]") {
  for (const double y : {0.3, -0.3}) {
    test::TunnelScanSpec spec;
    spec.people.push_back({15.0, y});
    const Run r = run(spec);
    REQUIRE(r.result.status == AvoidanceStatus::ok);
    REQUIRE(r.result.clusters.size() == 1);
    CHECK(r.result.clusters[0].offset_m * y < 0.0);
    CHECK(clearance_from(r.result, spec.people[0], 0.9) >= 0.9 - 1e-6);
  }
}

TEST_CASE("several people: the gap, or infeasible when every gap is too narrow", "[avoidance]") {
  SECTION("a person on the path and one beside it on the right: pass on the left") {
    test::TunnelScanSpec spec;
    spec.people.push_back({12.0, 0.0});
    spec.people.push_back({12.0, -1.3});  // outside the corridor, in the way on the right
    const Run r = run(spec);
    REQUIRE(r.result.status == AvoidanceStatus::ok);
    CHECK(r.result.clusters[0].offset_m > 0.0);
    for (const auto& p : spec.people) CHECK(clearance_from(r.result, p, 0.9) >= 0.9 - 1e-6);
  }
  SECTION("a row of people 1.3 m apart across the tunnel: infeasible") {
    test::TunnelScanSpec spec;
    for (const double y : {-2.6, -1.3, 0.0, 1.3, 2.6}) spec.people.push_back({14.0, y});
    const Run r = run(spec);
    CHECK(r.result.status == AvoidanceStatus::infeasible);
    CHECK(r.result.path_m.empty());
    INFO(r.result.reason);
    CHECK(r.result.reason.find("obstacle at 12.") != std::string::npos);
    CHECK(r.result.reason.find("widest gap") != std::string::npos);
    REQUIRE(r.result.clusters.size() == 1);
    // 0.8 m between the people's surfaces; their lit fronts look a little narrower.
    CHECK(r.result.clusters[0].widest_gap_clearance_m >= 0.4 - 1e-3);
    CHECK(r.result.clusters[0].widest_gap_clearance_m < 0.5);
  }
}

TEST_CASE("two people far apart: two clusters, back toward the centre between", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({9.0, 0.2});
  spec.people.push_back({30.0, -0.2});
  const Run r = run(spec);
  REQUIRE(r.result.status == AvoidanceStatus::ok);
  REQUIRE(r.result.clusters.size() == 2);
  CHECK(r.result.clusters[0].offset_m < 0.0);
  CHECK(r.result.clusters[1].offset_m > 0.0);
  // Held: points 2-3 (x = 7.5, 10.5) and 9-10 (x = 28.5, 31.5); blended 2 points either
  // side; the path at x = 19.5 (point 6) is back at the centre.
  CHECK(r.result.clusters[0].last_point == 3);
  CHECK(r.result.clusters[1].first_point == 9);
  CHECK(std::abs(r.result.offsets_m[6]) < 0.1);
  CHECK(r.result.offsets_m[5] < 0.0);
  CHECK(r.result.offsets_m[7] > 0.0);
  for (const auto& p : spec.people) CHECK(clearance_from(r.result, p, 0.9) >= 0.9 - 1e-6);
}

TEST_CASE("the transitions do not run into a person just outside the corridor", "[avoidance]") {
  // The first person blocks the path; one 3 m further on stands where a left swerve would
  // come back. Alone, the first one is passed on the left (the second is out of reach).
  test::TunnelScanSpec alone;
  alone.people.push_back({12.0, -0.05});
  const Run first = run(alone);
  REQUIRE(first.result.status == AvoidanceStatus::ok);
  REQUIRE(first.result.clusters[0].offset_m > 0.0);
  test::TunnelScanSpec spec = alone;
  spec.people.push_back({16.0, 1.0});
  const Run r = run(spec);
  REQUIRE(r.result.status == AvoidanceStatus::ok);
  INFO(r.result.reason);
  for (const auto& p : spec.people) CHECK(clearance_from(r.result, p, 0.9) >= 0.9 - 1e-6);
  CHECK(r.result.min_clearance_m >= 0.9);
}

TEST_CASE("a silted floor: points lifted onto the flat floor", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.flat_floor_height_m = 1.0;
  spec.people.push_back({12.0, 0.1});
  const Run r = run(spec);
  REQUIRE(r.result.status == AvoidanceStatus::ok);
  const double o = r.result.clusters[0].offset_m;
  CHECK(o < 0.0);
  // |y| < 2.275 m is on the flat silt (the circle meets it at 3.5 m): no lift.
  for (std::size_t i = 0; i < r.path.size(); ++i) CHECK(r.result.path_m[i].z() == Approx(-1.2));
}

TEST_CASE("NaN points are ignored; same result as without them", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.2});
  spec.dropout_probability = 0.1;  // NaN where the return is lost
  const Run r = run(spec);
  REQUIRE(r.result.status == AvoidanceStatus::ok);
  test::TunnelScan poisoned = r.scan;
  for (std::size_t i = 0; i < poisoned.xyzi.size(); i += 4 * 7) poisoned.xyzi[i + 1] = std::nanf("");
  const ObstacleDetection d = detect_obstacles(poisoned.view(), r.path, {});
  const LateralAvoidance a = avoid_obstacles(poisoned.view(), r.path, Eigen::Vector3d::UnitZ(), d,
                                             {}, {});
  REQUIRE(a.status == AvoidanceStatus::ok);
  CHECK(a.gathered_points < r.result.gathered_points);
  CHECK(a.clusters[0].offset_m * r.result.clusters[0].offset_m > 0.0);
  CHECK(a.clusters[0].clearance_m >= 0.9);
}

TEST_CASE("bad input: invalid_input with a reason, never a throw", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.0});
  const Run r = run(spec);
  const auto call = [&](const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& up,
                        const FloorCrossSection& section, const LateralAvoidanceParams& params) {
    return avoid_obstacles(r.scan.view(), path, up, r.detection, section, params);
  };
  LateralAvoidanceParams bad;
  bad.firefly.beta0 = 0.0;
  LateralAvoidance a = call(r.path, Eigen::Vector3d::UnitZ(), {}, bad);
  CHECK(a.status == AvoidanceStatus::invalid_input);
  CHECK(a.reason == "parameters: firefly.beta0 = 0 is outside (0, 100]");
  CHECK(a.path_m.empty());
  bad = {};
  bad.along_margin_m = std::nan("");
  CHECK(call(r.path, Eigen::Vector3d::UnitZ(), {}, bad).reason ==
        "parameters: avoidance.along_margin_m = nan is outside [0, 50] m");
  std::vector<Eigen::Vector3d> nan_path = r.path;
  nan_path[3].z() = std::nan("");
  CHECK(call(nan_path, Eigen::Vector3d::UnitZ(), {}, {}).reason == "path[3] is not finite");
  CHECK(call(r.path, Eigen::Vector3d::Zero(), {}, {}).status == AvoidanceStatus::invalid_input);
  CHECK(call({r.path[0]}, Eigen::Vector3d::UnitZ(), {}, {}).status == AvoidanceStatus::invalid_input);
  CHECK(call(r.path, Eigen::Vector3d::UnitZ(), {0.0, 0.0, 0.0}, {}).status ==
        AvoidanceStatus::invalid_input);
  std::vector<Eigen::Vector3d> back = r.path;
  std::swap(back[2], back[3]);
  CHECK(call(back, Eigen::Vector3d::UnitZ(), {}, {}).status == AvoidanceStatus::invalid_input);
  SECTION("a tunnel narrower than the vehicle plus margins: infeasible") {
    const LateralAvoidance narrow = call(r.path, Eigen::Vector3d::UnitZ(), {0.8, 0.8, 0.0}, {});
    CHECK(narrow.status == AvoidanceStatus::infeasible);
  }
}

TEST_CASE("deterministic for a seed", "[avoidance]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.3});
  spec.people.push_back({27.0, -0.1});
  const Run a = run(spec);
  const Run b = run(spec);
  REQUIRE(a.result.status == AvoidanceStatus::ok);
  CHECK(a.result.path_m == b.result.path_m);
  LateralAvoidanceParams other;
  other.firefly.seed = 99;
  const Run c = run(spec, other);
  REQUIRE(c.result.clusters.size() == a.result.clusters.size());
  for (std::size_t k = 0; k < a.result.clusters.size(); ++k) {
    CHECK(c.result.clusters[k].offset_m * a.result.clusters[k].offset_m > 0.0);
    CHECK(c.result.clusters[k].offset_m == Approx(a.result.clusters[k].offset_m).margin(0.15));
  }
}

// Timing; hidden: run with `ugv_lateral_avoidance_test "[.timing]"`.
TEST_CASE("timing of stage 8 on a 64 x 1024 scan", "[.timing]") {
  struct Case {
    const char* name;
    std::vector<test::Person> people;
  };
  const std::vector<Case> cases = {
      {"one person", {{12.0, 0.1}}},
      {"two people far apart", {{12.0, 0.1}, {27.0, -0.2}}},
      {"three clusters, one beside", {{9.0, -0.35}, {9.0, -1.75}, {21.0, 0.35}, {33.0, -0.05}}}};
  for (const Case& c : cases) {
    test::TunnelScanSpec spec;
    spec.people = c.people;
    spec.range_noise_m = 0.02;
    spec.dropout_probability = 0.02;
    const test::TunnelScan scan = test::make_tunnel_scan(spec);
    const std::vector<Eigen::Vector3d> path = straight_path(3.0);
    const ObstacleDetection detection = detect_obstacles(scan.view(), path, {});
    std::vector<double> ms;
    LateralAvoidance last;
    for (int k = 0; k < 300; ++k) {
      const auto start = std::chrono::steady_clock::now();
      last = avoid_obstacles(scan.view(), path, Eigen::Vector3d::UnitZ(), detection, {}, {});
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    WARN(c.name << ": " << to_string(last.status) << ", " << last.clusters.size() << " clusters, "
                << last.gathered_points << " points, " << last.rounds << " rounds; median "
                << ms[150] << " ms, p99 " << ms[297] << " ms; " << last.reason);
  }
}

}  // namespace
}  // namespace flisp::ugv

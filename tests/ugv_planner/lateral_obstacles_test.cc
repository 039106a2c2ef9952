// Stage 8's input: the floor cross-section, the path frame and the points standing on the
// floor across the drivable width (lateral_obstacles.h), on analytic OS1-64 scans.
#include "components/ugv_planner/lateral_obstacles.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

// The floor path of tunnel_scan's level LiDAR (1.2 m above the floor on the axis).
std::vector<Eigen::Vector3d> straight_path(double step_m = 3.0, double floor_z_m = -1.2) {
  std::vector<Eigen::Vector3d> path;
  for (double x = 1.5; x <= 49.5 + 1e-9; x += step_m) path.emplace_back(x, 0.0, floor_z_m);
  return path;
}

std::vector<LateralObstaclePoint> gather(const test::TunnelScan& scan, const PathFrame& frame,
                                         const FloorCrossSection& section, double half_width_m = 3.2) {
  return gather_lateral_obstacles(scan.view(), frame, section, {}, 0.0, frame.length_m(),
                                  -half_width_m, half_width_m);
}

TEST_CASE("the floor's rise across a circular and a silted cross-section", "[lateral]") {
  const FloorCrossSection circle;  // R = d = 6.5
  CHECK(circle.validate().empty());
  CHECK(circle.floor_rise_m(0.0) == 0.0);
  CHECK(circle.floor_rise_m(3.0) == Approx(6.5 - std::sqrt(6.5 * 6.5 - 9.0)));
  CHECK(circle.floor_rise_m(-3.0) == circle.floor_rise_m(3.0));
  CHECK(circle.floor_rise_m(7.0) == 6.5);
  FloorCrossSection silt{6.5, 5.5, 0.0};  // 1 m of silt: flat where the circle is lower
  CHECK(silt.floor_rise_m(2.0) == 0.0);
  CHECK(silt.floor_rise_m(4.0) == Approx(5.5 - std::sqrt(6.5 * 6.5 - 16.0)));
  FloorCrossSection offset{6.5, 6.5, 1.0};  // the path 1 m left of the axis
  CHECK(offset.rise_from_path_m(0.0) == 0.0);
  CHECK(offset.rise_from_path_m(-1.0) == Approx(-offset.floor_rise_m(1.0)));
  CHECK(offset.rise_from_path_m(1.0) == Approx(offset.floor_rise_m(2.0) - offset.floor_rise_m(1.0)));
  CHECK(FloorCrossSection{0.0, 6.5, 0.0}.validate() == "cross_section.radius_m = 0 is outside (0, 100] m");
  CHECK_FALSE(FloorCrossSection{6.5, 7.0, 0.0}.validate().empty());
  CHECK_FALSE(FloorCrossSection{6.5, 6.5, std::nan("")}.validate().empty());
}

TEST_CASE("path frame: arc lengths, lateral directions, monotone", "[lateral]") {
  const std::vector<Eigen::Vector3d> path = {{1, 0, -1}, {4, 0, -1}, {7, 3, -1}};
  const PathFrame f = make_path_frame(path, Eigen::Vector3d(0, 0, 2));
  CHECK(f.up.isApprox(Eigen::Vector3d::UnitZ()));
  CHECK(f.arc_m[1] == Approx(3.0));
  CHECK(f.arc_m[2] == Approx(3.0 + std::sqrt(18.0)));
  CHECK(f.lateral[0].isApprox(Eigen::Vector3d::UnitY()));
  CHECK(f.lateral[2].isApprox(Eigen::Vector3d(-1, 1, 0).normalized()));
  CHECK(f.lateral[1].isApprox(Eigen::Vector3d(-std::sin(M_PI / 8), std::cos(M_PI / 8), 0)));
  CHECK(f.monotone);
  CHECK(f.segment_at(-1.0) == 0);
  CHECK(f.segment_at(3.5) == 1);
  CHECK(f.segment_at(100.0) == 1);
  CHECK_FALSE(make_path_frame({{1, 0, 0}, {5, 0, 0}, {3, 0, 0}, {9, 0, 0}}, Eigen::Vector3d::UnitZ()).monotone);
}

TEST_CASE("an empty tunnel: the rising floor and the walls are not obstacles", "[lateral]") {
  const PathFrame frame = make_path_frame(straight_path(), Eigen::Vector3d::UnitZ());
  SECTION("circular floor: 0.2 m above the path from 1.6 m aside, 0.84 m at 3.2 m") {
    const test::TunnelScan scan = test::make_tunnel_scan({});
    CHECK(gather(scan, frame, {}).empty());
    // Measured from the path's height instead, the floor beside it would count.
    FloorCrossSection flat_assumed{6.5, 1e-3, 0.0};  // rise ~0 across the window
    CHECK(gather(scan, frame, flat_assumed).size() > 1000);
  }
  SECTION("a silted, flat floor") {
    test::TunnelScanSpec spec;
    spec.flat_floor_height_m = 1.0;
    const test::TunnelScan scan = test::make_tunnel_scan(spec);
    CHECK(gather(scan, frame, {6.5, 5.5, 0.0}).empty());
    CHECK(gather(scan, frame, {6.5, 5.5, 0.0}, 4.5).empty());  // to where the circle rises
  }
  SECTION("noise and dropouts") {
    test::TunnelScanSpec spec;
    spec.range_noise_m = 0.02;
    spec.dropout_probability = 0.02;
    CHECK(gather(test::make_tunnel_scan(spec), frame, {}).empty());
  }
}

TEST_CASE("people across the drivable width, measured from the local floor", "[lateral]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.0});
  spec.people.push_back({20.0, 2.0});   // outside stage 7's +-0.4 m corridor
  spec.people.push_back({30.0, -4.0});  // beyond the window
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const PathFrame frame = make_path_frame(straight_path(), Eigen::Vector3d::UnitZ());
  const std::vector<LateralObstaclePoint> points = gather(scan, frame, {});
  std::size_t first = 0, second = 0;
  double previous_arc = -1.0;
  for (const LateralObstaclePoint& p : points) {
    CHECK(p.arc_length_m >= previous_arc);  // sorted
    previous_arc = p.arc_length_m;
    const Eigen::Vector3f q = scan.view().at(p.cloud_index);
    CHECK(p.arc_length_m == Approx(q.x() - 1.5).margin(1e-4));
    CHECK(p.lateral_offset_m == Approx(q.y()).margin(1e-4));
    // Height above the floor at the point's own lateral offset: that person's base.
    const double floor_z = test::floor_height_m(spec, q.y()) - test::floor_height_m(spec, 0.0) - 1.2;
    CHECK(p.height_above_floor_m == Approx(q.z() - floor_z).margin(1e-4));
    CHECK(p.height_above_floor_m >= 0.2);
    CHECK(p.height_above_floor_m <= 1.5);
    if (std::abs(q.x() - 12.0) < 0.3 && std::abs(q.y()) <= 0.26) ++first;
    else if (std::abs(q.x() - 20.0) < 0.3 && std::abs(q.y() - 2.0) <= 0.26) ++second;
    else FAIL("a point of no person: " << q.transpose());
  }
  CHECK(first > 20);
  CHECK(second > 10);
  // The second person stands on floor 0.31 m higher than the path: its points reach
  // 0.31 + 1.5 m above the path.
  double highest = 0.0;
  for (const LateralObstaclePoint& p : points)
    if (p.lateral_offset_m > 1.0) highest = std::max(highest, p.height_above_floor_m);
  CHECK(highest <= 1.5);

  SECTION("the arc and lateral windows") {
    const auto near = gather_lateral_obstacles(scan.view(), frame, {}, {}, 0.0, 15.0, -3.2, 3.2);
    CHECK(near.size() == first);
    const auto left = gather_lateral_obstacles(scan.view(), frame, {}, {}, 0.0, 50.0, 1.0, 3.2);
    CHECK(left.size() == second);
  }
}

TEST_CASE("NaN, infinite and near points are skipped; unusable input gathers nothing", "[lateral]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> x = {5.0f, nan, 5.0f, inf, 0.1f, 6.0f};
  std::vector<float> y = {0.0f, 0.0f, nan, 0.0f, 0.0f, 1.0f};
  std::vector<float> z = {-0.5f, -0.5f, -0.5f, -0.5f, -0.1f, -0.5f};
  const CloudView cloud = CloudView::planar(x.data(), y.data(), z.data(), 1, x.size(), false);
  const std::vector<Eigen::Vector3d> path = {{0.0, 0.0, -1.2}, {10.0, 0.0, -1.2}};
  const PathFrame frame = make_path_frame(path, Eigen::Vector3d::UnitZ());
  std::size_t tests = 0;
  const auto points = gather_lateral_obstacles(cloud, frame, {}, {}, 0.0, 10.0, -3.0, 3.0, &tests);
  REQUIRE(points.size() == 2);
  CHECK(points[0].cloud_index == 0);
  CHECK(points[0].height_above_floor_m == Approx(0.7).margin(1e-6));
  CHECK(points[1].cloud_index == 5);
  CHECK(points[1].height_above_floor_m ==
        Approx(0.7 - FloorCrossSection{}.floor_rise_m(1.0)).margin(1e-6));
  CHECK(tests >= 2);
  CHECK(gather_lateral_obstacles(CloudView{}, frame, {}, {}, 0.0, 10.0, -3.0, 3.0).empty());
  const PathFrame back = make_path_frame({{5, 0, -1}, {1, 0, -1}, {9, 0, -1}}, Eigen::Vector3d::UnitZ());
  CHECK(gather_lateral_obstacles(cloud, back, {}, {}, 0.0, 20.0, -3.0, 3.0).empty());
  LateralGatherParams bad;
  bad.max_height_m = 0.1;
  CHECK(bad.validate() == "avoidance.max_height_m = 0.1 is outside (min_height_m = 0.2, 100] m");
  CHECK(gather_lateral_obstacles(cloud, frame, {}, bad, 0.0, 10.0, -3.0, 3.0).empty());
}

// The definition: every point against every segment, the foot on the least-overshot one.
std::vector<std::size_t> brute_force(const CloudView& cloud, const PathFrame& f,
                                     const FloorCrossSection& section, double lat_lo, double lat_hi) {
  std::vector<std::size_t> out;
  const LateralGatherParams g;
  for (std::size_t index = 0; index < cloud.size(); ++index) {
    const Eigen::Vector3d p = cloud.at(index).cast<double>();
    if (!p.allFinite() || p.norm() < g.min_point_range_m) continue;
    double best = 1e300;
    Eigen::Vector3d local = Eigen::Vector3d::Zero();
    std::size_t seg = 0;
    for (std::size_t i = 0; i < f.segments.size(); ++i) {
      const Eigen::Vector3d q = f.segments[i].rotation.transpose() * (p - f.points[i]);
      const double over = std::max({0.0, -q.x(), q.x() - f.segments[i].length_m});
      if (over < best) {
        best = over;
        local = q;
        seg = i;
      }
      if (over == 0.0) break;
    }
    const double s = f.arc_m[seg] + local.x();
    const double h = local.z() - section.rise_from_path_m(local.y());
    if (best <= 1.0 && local.y() >= lat_lo && local.y() <= lat_hi && s >= 0.0 &&
        s <= f.length_m() && h >= g.min_height_m && h <= g.max_height_m)
      out.push_back(index);
  }
  return out;
}

TEST_CASE("the grid agrees with testing every point against every segment", "[lateral]") {
  // A left bend (radius 60 m) on a tilted sensor's path, a silted floor, people about.
  test::TunnelScanSpec spec;
  spec.curve_start_x_m = 5.0;
  spec.curve_radius_m = 60.0;
  spec.flat_floor_height_m = 0.5;
  spec.range_noise_m = 0.02;
  for (int k = 0; k < 8; ++k) spec.people.push_back({8.0 + 4.0 * k, -2.5 + 0.7 * k});
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  std::vector<Eigen::Vector3d> path;
  for (double s = -3.5; s <= 40.0; s += 2.0) {
    const double theta = std::max(0.0, s) / 60.0;
    const double x = s < 0.0 ? 5.0 + s : 5.0 + 60.0 * std::sin(theta);
    const double y = s < 0.0 ? 0.0 : 60.0 - 60.0 * std::cos(theta);
    path.emplace_back(x, y, -1.2);
  }
  const PathFrame frame = make_path_frame(path, Eigen::Vector3d::UnitZ());
  const FloorCrossSection section{6.5, 6.0, 0.0};
  const auto fast = gather_lateral_obstacles(scan.view(), frame, section, {}, 0.0, frame.length_m(), -3.2, 3.2);
  std::vector<std::size_t> fast_indices;
  for (const auto& p : fast) fast_indices.push_back(p.cloud_index);
  std::sort(fast_indices.begin(), fast_indices.end());
  const std::vector<std::size_t> slow = brute_force(scan.view(), frame, section, -3.2, 3.2);
  CHECK(fast_indices == slow);
  CHECK(slow.size() > 100);
}

}  // namespace
}  // namespace flisp::ugv

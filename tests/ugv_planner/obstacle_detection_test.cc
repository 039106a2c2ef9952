// Stage 7: path-centric obstacle detection (eq. 15-16), on analytic OS1-64 scans and
// on synthetic clouds, against a brute-force test of every point in every box.
#include "components/ugv_planner/obstacle_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "components/ugv_planner/stage_timer.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

// The LiDAR 1.2 m above the floor (tunnel_scan's default): the path on the floor in
// the LiDAR frame, from x = 1.5 m every step_m to 49.5 m.
std::vector<Eigen::Vector3d> straight_path(double step_m = 3.0, double floor_z_m = -1.2) {
  std::vector<Eigen::Vector3d> path;
  for (double x = 1.5; x <= 49.5 + 1e-9; x += step_m) path.emplace_back(x, 0.0, floor_z_m);
  return path;
}

// The geometry tests below use the prototype's corridor, r = 0.4 m (the default is
// W_v/2 + M_s = 0.9 m, see ObstacleDetectionParams).
ObstacleDetectionParams prototype_corridor() {
  ObstacleDetectionParams params;
  params.lateral_half_width_m = 0.4;
  return params;
}

ObstacleDetection detect(const test::TunnelScan& scan, const std::vector<Eigen::Vector3d>& path,
                         const ObstacleDetectionParams& params = prototype_corridor()) {
  return detect_obstacles(scan.view(), path, params);
}

std::size_t total_hits(const ObstacleDetection& d) {
  std::size_t total = 0;
  for (const auto& hits : d.segment_hits) total += hits.size();
  return total;
}

std::vector<std::size_t> blocked_segments(const ObstacleDetection& d) {
  std::vector<std::size_t> blocked;
  for (std::size_t i = 0; i < d.segment_hits.size(); ++i)
    if (!d.segment_hits[i].empty()) blocked.push_back(i);
  return blocked;
}

// An unorganized cloud from explicit points (planar arrays).
struct PointList {
  std::vector<float> x, y, z;
  void add(const Eigen::Vector3d& p) {
    x.push_back(static_cast<float>(p.x()));
    y.push_back(static_cast<float>(p.y()));
    z.push_back(static_cast<float>(p.z()));
  }
  CloudView view() const { return CloudView::planar(x.data(), y.data(), z.data(), 1, x.size(), false); }
};

TEST_CASE("an empty tunnel: no point in any box", "[obstacles]") {
  const ObstacleDetection d = detect(test::make_tunnel_scan({}), straight_path());
  CHECK(d.checked_path_points == 13);  // floor(0.8 * 17)
  REQUIRE(d.segment_hits.size() == 12);
  CHECK(total_hits(d) == 0);
  CHECK(d.points.empty());
  CHECK_FALSE(d.blocked());
  CHECK(d.first_blocked_segment == ObstacleDetection::kNone);
  CHECK(d.degenerate_segments == 0);
}

TEST_CASE("one person on the path: hits in the segment that holds it", "[obstacles]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0});
  const ObstacleDetection d = detect(test::make_tunnel_scan(spec), straight_path());
  // Path points at 1.5 + 3k: the person (x in [9.75, 10.25]) lies in segment 2, [7.5, 10.5].
  CHECK(blocked_segments(d) == std::vector<std::size_t>{2});
  CHECK(d.first_blocked_segment == 2);
  CHECK(d.hits(2) > 20);
  REQUIRE(d.points.size() == d.hits(2));
  for (const ObstaclePoint& o : d.points) {
    CHECK(o.segment == 2);
    // Arc length from path[0] (x = 1.5): the lit front half of the cylinder.
    CHECK(o.arc_length_m + 1.5 == Approx(o.point.x()).margin(1e-5));
    CHECK(o.arc_length_m + 1.5 >= 9.74);
    CHECK(o.arc_length_m + 1.5 <= 10.01);
    CHECK(std::abs(o.lateral_offset_m) <= 0.25 + 1e-3);
    CHECK(o.lateral_offset_m == Approx(o.point.y()).margin(1e-5));
    CHECK(o.height_above_path_m >= 0.2);
    CHECK(o.height_above_path_m <= 1.5);
  }
}

TEST_CASE("a person beside the path, outside r, is not an obstacle", "[obstacles]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.7});   // nearest surface 0.45 m from the path > r = 0.4
  spec.people.push_back({20.0, -0.8});  // right of the path
  const ObstacleDetection d = detect(test::make_tunnel_scan(spec), straight_path());
  CHECK(total_hits(d) == 0);
  CHECK_FALSE(d.blocked());

  SECTION("a wider corridor catches them") {
    ObstacleDetectionParams wide;
    wide.lateral_half_width_m = 0.6;
    const ObstacleDetection w = detect(test::make_tunnel_scan(spec), straight_path(), wide);
    CHECK(blocked_segments(w) == std::vector<std::size_t>{2, 6});
    for (const ObstaclePoint& o : w.points) CHECK(std::abs(o.lateral_offset_m) >= 0.45 - 1e-3);
  }
  SECTION("a person reaching into the corridor: only the part inside") {
    test::TunnelScanSpec half;
    half.people.push_back({10.0, 0.5});  // surface from 0.25 to 0.75 m left
    const ObstacleDetection h = detect(test::make_tunnel_scan(half), straight_path());
    CHECK(blocked_segments(h) == std::vector<std::size_t>{2});
    for (const ObstaclePoint& o : h.points) {
      CHECK(o.lateral_offset_m >= 0.25 - 1e-3);
      CHECK(o.lateral_offset_m <= 0.4);
    }
  }
}

TEST_CASE("several people: each in its own segment, the first blocked is the nearest",
          "[obstacles]") {
  test::TunnelScanSpec spec;
  // Placed so that no one hides another from the LiDAR (at 1.2 m, shorter than them).
  spec.people.push_back({25.0, 0.35});   // segment 7: [22.5, 25.5]
  spec.people.push_back({10.0, -0.35});  // segment 2
  spec.people.push_back({33.0, 0.0});    // segment 10: [31.5, 34.5]
  spec.people.push_back({16.0, 1.5});   // beside the path
  const ObstacleDetection d = detect(test::make_tunnel_scan(spec), straight_path());
  CHECK(blocked_segments(d) == std::vector<std::size_t>{2, 7, 10});
  CHECK(d.first_blocked_segment == 2);
  // Points are listed once, in row-major order, each with its segment.
  std::size_t last_index = 0;
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    if (k > 0) CHECK(d.points[k].cloud_index > last_index);
    last_index = d.points[k].cloud_index;
  }
  for (std::size_t i = 0; i < d.segment_hits.size(); ++i)
    for (const std::size_t k : d.segment_hits[i]) CHECK(d.points[k].segment == i);

  SECTION("min_points_to_block skips a segment with too few points") {
    ObstacleDetectionParams strict = prototype_corridor();
    strict.min_points_to_block = d.hits(2) + 1;
    const ObstacleDetection s = detect(test::make_tunnel_scan(spec), straight_path(), strict);
    CHECK(s.first_blocked_segment != 2);
    CHECK(s.hits(2) == d.hits(2));
  }
}

TEST_CASE("the ceiling above z_max and the floor below z_min are not obstacles", "[obstacles]") {
  // A 2 m pipe, the LiDAR 0.6 m above its invert: within 0.4 m of the path the floor
  // is at most 0.084 m and the ceiling at least 1.917 m above the path (z = -0.6).
  test::TunnelScanSpec spec;
  spec.radius_m = 1.0;
  spec.sensor_height_m = 0.6;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const std::vector<Eigen::Vector3d> path = straight_path(3.0, -0.6);
  CHECK(total_hits(detect(scan, path)) == 0);

  ObstacleDetectionParams tall = prototype_corridor();
  tall.max_height_above_path_m = 2.0;
  const ObstacleDetection ceiling = detect(scan, path, tall);
  CHECK(total_hits(ceiling) > 0);
  for (const ObstaclePoint& o : ceiling.points) CHECK(o.height_above_path_m >= 1.9);

  ObstacleDetectionParams low = prototype_corridor();
  low.min_height_above_path_m = 0.05;
  const ObstacleDetection floor = detect(scan, path, low);
  CHECK(total_hits(floor) > 0);
  for (const ObstaclePoint& o : floor.points) CHECK(o.height_above_path_m <= 0.09);

  SECTION("exact limits on synthetic points") {
    PointList cloud;
    for (const double h : {0.1, 0.19, 0.21, 0.85, 1.49, 1.51, 3.0}) cloud.add({5.0, 0.0, -1.2 + h});
    const ObstacleDetection d = detect_obstacles(cloud.view(), straight_path(), {});
    REQUIRE(d.points.size() == 3);
    CHECK(d.points[0].height_above_path_m == Approx(0.21).margin(1e-6));
    CHECK(d.points[1].height_above_path_m == Approx(0.85).margin(1e-6));
    CHECK(d.points[2].height_above_path_m == Approx(1.49).margin(1e-6));
    CHECK(blocked_segments(d) == std::vector<std::size_t>{1});
  }
}

TEST_CASE("a curved path: the boxes turn with it", "[obstacles]") {
  // Tunnel straight to x = 5 m, then a left arc of radius 30 m about (5, 30).
  test::TunnelScanSpec spec;
  spec.curve_start_x_m = 5.0;
  spec.curve_radius_m = 30.0;
  spec.curve_left = true;
  const Eigen::Vector2d centre(5.0, 30.0);
  const auto on_arc = [&](double s_m, double left_m) {  // s_m measured from x = 5 m
    const double theta = s_m / 30.0;
    const double radius = 30.0 - left_m;
    return Eigen::Vector2d(centre.x() + radius * std::sin(theta),
                           centre.y() - radius * std::cos(theta));
  };
  std::vector<Eigen::Vector3d> path;
  for (double s = -3.5; s <= 45.0; s += 1.5) {
    const Eigen::Vector2d p = s < 0.0 ? Eigen::Vector2d(5.0 + s, 0.0) : on_arc(s, 0.0);
    path.emplace_back(p.x(), p.y(), -1.2);
  }
  const Eigen::Vector2d person = on_arc(15.0, 0.0);  // 15 m into the arc, on the axis
  const Eigen::Vector2d beside = on_arc(9.0, 0.9);   // 0.65 m left of the axis at its surface
  spec.people.push_back({person.x(), person.y()});
  spec.people.push_back({beside.x(), beside.y()});
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  // World frame = LiDAR frame here (LiDAR at the origin, 1.2 m above the floor).
  const ObstacleDetection d = detect(scan, path);
  // path[k] is at arc length 1.5 k from path[0] (x = 1.5 m, 3.5 m before the arc):
  // the person (arc length 18.5 +- 0.25 m) lies in segment 12, [18, 19.5].
  CHECK(blocked_segments(d) == std::vector<std::size_t>{12});
  REQUIRE_FALSE(d.points.empty());
  for (const ObstaclePoint& o : d.points) {
    CHECK(o.arc_length_m == Approx(18.5).margin(0.3));
    CHECK(std::abs(o.lateral_offset_m) <= 0.26);
  }
  SECTION("an unrotated box along x would have missed the person") {
    // The segment's heading is ~0.5 rad: the person is 3.6 m left of the line y = 0.
    CHECK(person.y() > 3.0);
  }
}

TEST_CASE("rotated boxes: exact lateral limits on a diagonal and a sloped path",
          "[obstacles]") {
  const Eigen::Vector3d heading = Eigen::Vector3d(1.0, 1.0, 0.2).normalized();
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(heading).normalized();
  const Eigen::Vector3d box_up = heading.cross(left);
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k < 10; ++k) path.push_back(Eigen::Vector3d(1.0, 0.0, -1.0) + heading * k);
  PointList cloud;
  const auto local = [&](double s, double lateral, double height) -> Eigen::Vector3d {
    return Eigen::Vector3d(1.0, 0.0, -1.0) + heading * s + left * lateral + box_up * height;
  };
  cloud.add(local(3.5, 0.39, 1.0));   // segment 3, inside
  cloud.add(local(3.5, 0.41, 1.0));   // outside laterally
  cloud.add(local(3.5, -0.39, 0.3));  // inside, right
  cloud.add(local(3.5, -0.41, 0.3));
  cloud.add(local(5.5, 0.0, 0.19));   // below z_min (measured across the slope)
  cloud.add(local(5.5, 0.0, 1.51));   // above z_max
  cloud.add(local(6.5, 0.0, 1.0));    // segment 6, inside
  const ObstacleDetection d = detect_obstacles(cloud.view(), path, prototype_corridor());
  CHECK(d.checked_path_points == 8);
  REQUIRE(d.points.size() == 3);
  CHECK(d.points[0].cloud_index == 0);
  CHECK(d.points[0].lateral_offset_m == Approx(0.39).margin(1e-5));
  CHECK(d.points[0].arc_length_m == Approx(3.5).margin(1e-5));
  CHECK(d.points[1].cloud_index == 2);
  CHECK(d.points[1].lateral_offset_m == Approx(-0.39).margin(1e-5));
  CHECK(d.points[2].cloud_index == 6);
  CHECK(d.points[2].segment == 6);
  CHECK(blocked_segments(d) == std::vector<std::size_t>{3, 6});
}

TEST_CASE("points beyond the checked fraction of the path are ignored", "[obstacles]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({42.0, 0.0});  // segment 13; only segments 0-11 are checked
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const ObstacleDetection d = detect(scan, straight_path());
  CHECK(d.segment_hits.size() == 12);
  CHECK(total_hits(d) == 0);

  ObstacleDetectionParams all;
  all.checked_fraction = 1.0;
  const ObstacleDetection full = detect(scan, straight_path(), all);
  CHECK(full.segment_hits.size() == 16);
  CHECK(blocked_segments(full) == std::vector<std::size_t>{13});
}

TEST_CASE("NaN, inf and near-zero points are skipped; short paths check nothing",
          "[obstacles]") {
  PointList cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  cloud.x = {5.0f, nan, 5.0f, inf, 0.0f, 5.0f};
  cloud.y = {0.0f, 0.0f, nan, 0.0f, 0.0f, 0.0f};
  cloud.z = {inf, -0.5f, -0.5f, -0.5f, 0.0f, -0.5f};
  // A path through the origin, where the driver's zero points are.
  const std::vector<Eigen::Vector3d> path = {{-2.0, 0.0, -1.0}, {8.0, 0.0, -1.0},
                                             {9.0, 0.0, -1.0}};
  ObstacleDetectionParams all;
  all.checked_fraction = 1.0;
  const ObstacleDetection d = detect_obstacles(cloud.view(), path, all);
  REQUIRE(d.points.size() == 1);
  CHECK(d.points[0].cloud_index == 5);

  CHECK(detect_obstacles(cloud.view(), {{1.0, 0.0, -1.0}}, all).segment_hits.empty());
  CHECK(detect_obstacles(cloud.view(), {}, all).points.empty());
  CHECK(detect_obstacles(CloudView{}, path, all).points.empty());
  // A repeated path point is a degenerate segment without a box.
  const ObstacleDetection repeated =
      detect_obstacles(cloud.view(), {{-2.0, 0.0, -1.0}, {-2.0, 0.0, -1.0}, {8.0, 0.0, -1.0}}, all);
  CHECK(repeated.degenerate_segments == 1);
  CHECK(blocked_segments(repeated) == std::vector<std::size_t>{1});
}

TEST_CASE("bad input is refused with a message naming it", "[obstacles]") {
  ObstacleDetectionParams p;
  CHECK(p.validate().empty());
  p.lateral_half_width_m = -1.0;
  CHECK(p.validate() == "obstacles.lateral_half_width_m = -1 is outside (0, 100] m");
  p = {};
  p.max_height_above_path_m = 0.1;
  CHECK(p.validate() ==
        "obstacles.max_height_above_path_m = 0.1 is outside (min_height_above_path_m = 0.2, 100] m");
  p = {};
  p.checked_fraction = std::nan("");
  CHECK(p.validate() == "obstacles.checked_fraction = nan is outside (0, 1]");
  p = {};
  p.grid_cell_length_m = 0.0;
  CHECK_FALSE(p.validate().empty());
  p = {};
  p.min_points_to_block = 0;
  CHECK_FALSE(p.validate().empty());

  PointList cloud;
  cloud.add({5.0, 0.0, -0.5});
  ObstacleDetectionParams bad;
  bad.checked_fraction = 2.0;
  CHECK_THROWS_WITH(detect_obstacles(cloud.view(), straight_path(), bad),
                    "detect_obstacles: obstacles.checked_fraction = 2 is outside (0, 1]");
  std::vector<Eigen::Vector3d> path = straight_path();
  path[3].y() = std::nan("");
  CHECK_THROWS_AS(detect_obstacles(cloud.view(), path, {}), std::invalid_argument);
  CHECK_THROWS_AS(detect_obstacles(cloud.view(), straight_path(), {}, Eigen::Vector3d::Zero()),
                  std::invalid_argument);
}

// The definition, for every point and every checked segment: eq. (15)-(16) with R_i as
// an explicit matrix.
struct BruteForce {
  std::vector<std::vector<std::size_t>> segment_cloud_indices;
  std::vector<std::size_t> obstacle_cloud_indices;
  std::vector<std::size_t> obstacle_segments;
};

BruteForce brute_force(const CloudView& cloud, const std::vector<Eigen::Vector3d>& path,
                       const ObstacleDetectionParams& params, const Eigen::Vector3d& up) {
  const std::size_t n = path.size();
  const auto checked = std::min(
      n, static_cast<std::size_t>(std::floor(params.checked_fraction * static_cast<double>(n) + 1e-9)));
  const std::size_t segments = checked >= 2 ? checked - 1 : 0;
  BruteForce out;
  out.segment_cloud_indices.resize(segments);
  const Eigen::Vector3d up_unit = up.normalized();
  for (std::size_t index = 0; index < cloud.size(); ++index) {
    const Eigen::Vector3d p = cloud.at(index).cast<double>();
    if (!p.allFinite() || p.squaredNorm() < params.min_point_range_m * params.min_point_range_m)
      continue;
    bool first = true;
    for (std::size_t i = 0; i < segments; ++i) {
      const Eigen::Vector3d delta = path[i + 1] - path[i];
      const double length = delta.norm();
      if (!(length >= 1e-9)) continue;
      const Eigen::Vector3d u = delta / length;
      const Eigen::Vector3d lateral = up_unit.cross(u);
      if (!(lateral.norm() > 1e-9)) continue;
      Eigen::Matrix3d rotation;
      rotation.col(0) = u;
      rotation.col(1) = lateral / lateral.norm();
      rotation.col(2) = u.cross(rotation.col(1));
      const Eigen::Vector3d q = rotation.transpose() * (p - 0.5 * (path[i] + path[i + 1]));
      const bool inside = std::abs(q.x()) <= 0.5 * length &&
                          std::abs(q.y()) <= params.lateral_half_width_m &&
                          q.z() >= params.min_height_above_path_m &&
                          q.z() <= params.max_height_above_path_m;
      if (!inside) continue;
      out.segment_cloud_indices[i].push_back(index);
      if (first) {
        out.obstacle_cloud_indices.push_back(index);
        out.obstacle_segments.push_back(i);
        first = false;
      }
    }
  }
  return out;
}

TEST_CASE("the grid agrees exactly with a brute-force test of every box", "[obstacles]") {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };

    ObstacleDetectionParams params;
    params.lateral_half_width_m = uniform(0.1, 1.0);
    params.min_height_above_path_m = uniform(-0.5, 0.5);
    params.max_height_above_path_m = params.min_height_above_path_m + uniform(0.3, 2.0);
    params.checked_fraction = uniform(0.3, 1.0);
    params.grid_cell_length_m = uniform(0.05, 5.0);
    params.max_grid_cells = seed % 5 == 0 ? 3 : 65536;  // forces longer cells
    const Eigen::Vector3d up =
        seed % 3 == 0 ? Eigen::Vector3d(uniform(-0.2, 0.2), uniform(-0.2, 0.2), 2.0)
                      : Eigen::Vector3d::UnitZ();

    // A wandering, climbing path, sometimes doubling back, sometimes with a repeated point.
    std::vector<Eigen::Vector3d> path;
    Eigen::Vector3d p(uniform(0.5, 2.0), uniform(-1.0, 1.0), uniform(-1.5, -0.5));
    double heading = uniform(-0.5, 0.5);
    const std::size_t n = 2 + rng() % 60;
    const double turn = seed % 4 == 0 ? 1.2 : 0.3;
    for (std::size_t k = 0; k < n; ++k) {
      path.push_back(p);
      if (unit(rng) < 0.05) continue;  // repeated point
      heading += uniform(-turn, turn);
      const double step = uniform(0.3, 3.0);
      p += Eigen::Vector3d(std::cos(heading), std::sin(heading), uniform(-0.15, 0.15)) * step;
    }

    // Half the points near the boxes (just inside and outside them), half anywhere.
    Eigen::AlignedBox3d region;
    for (const auto& q : path) region.extend(q);
    PointList cloud;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int k = 0; k < 20000; ++k) {
      const double pick = unit(rng);
      if (pick < 0.01) {
        cloud.x.push_back(nan);
        cloud.y.push_back(0.0f);
        cloud.z.push_back(0.0f);
        continue;
      }
      if (pick < 0.015) {
        cloud.x.push_back(1.0f);
        cloud.y.push_back(std::numeric_limits<float>::infinity());
        cloud.z.push_back(0.0f);
        continue;
      }
      if (pick < 0.5 && path.size() >= 2) {
        const std::size_t i = rng() % (path.size() - 1);
        const SegmentBox box = segment_box(path[i], path[i + 1], up);
        if (!box.valid) continue;
        const Eigen::Vector3d local(
            uniform(-0.6, 0.6) * box.length_m, uniform(-1.2, 1.2) * params.lateral_half_width_m,
            uniform(params.min_height_above_path_m - 0.3, params.max_height_above_path_m + 0.3));
        cloud.add(box.centre + box.rotation * local);
        continue;
      }
      cloud.add(Eigen::Vector3d(uniform(region.min().x() - 3.0, region.max().x() + 3.0),
                                uniform(region.min().y() - 3.0, region.max().y() + 3.0),
                                uniform(region.min().z() - 1.0, region.max().z() + 2.5)));
    }

    const ObstacleDetection fast = detect_obstacles(cloud.view(), path, params, up);
    const BruteForce slow = brute_force(cloud.view(), path, params, up);
    REQUIRE(fast.segment_hits.size() == slow.segment_cloud_indices.size());
    std::size_t total = 0;
    for (std::size_t i = 0; i < fast.segment_hits.size(); ++i) {
      std::vector<std::size_t> indices;
      for (const std::size_t k : fast.segment_hits[i]) indices.push_back(fast.points[k].cloud_index);
      CHECK(indices == slow.segment_cloud_indices[i]);
      total += indices.size();
    }
    std::vector<std::size_t> fast_indices, fast_segments;
    for (const ObstaclePoint& o : fast.points) {
      fast_indices.push_back(o.cloud_index);
      fast_segments.push_back(o.segment);
    }
    CHECK(fast_indices == slow.obstacle_cloud_indices);
    CHECK(fast_segments == slow.obstacle_segments);
    std::size_t first_blocked = ObstacleDetection::kNone;
    for (std::size_t i = 0; i < slow.segment_cloud_indices.size(); ++i) {
      if (!slow.segment_cloud_indices[i].empty()) {
        first_blocked = i;
        break;
      }
    }
    CHECK(fast.first_blocked_segment == first_blocked);
    if (fast.segment_hits.size() >= 2) CHECK(total > 0);
    // The broad phase leaves far fewer box tests than points x segments.
    CHECK(fast.box_tests < cloud.x.size() * std::max<std::size_t>(1, fast.segment_hits.size()));
  }
}

TEST_CASE("on a full OS1-64 scan the broad phase leaves few box tests", "[obstacles]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.1});
  spec.people.push_back({27.0, -0.2});
  spec.range_noise_m = 0.02;
  spec.dropout_probability = 0.02;
  spec.yaw_rad = 0.05;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const std::vector<Eigen::Vector3d> path = straight_path(0.5);  // 97 points over 48 m
  const ObstacleDetection d = detect(scan, path);
  CHECK(d.blocked());
  // Fewer box tests than 1 per 10 points (brute force: 76 per point).
  CHECK(d.box_tests * 10 < scan.rows * scan.cols);
}

TEST_CASE("timing on a 64 x 1024 scan with a 50 m path", "[.benchmark][obstacles]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({12.0, 0.1});
  spec.people.push_back({27.0, -0.2});
  spec.range_noise_m = 0.02;
  spec.dropout_probability = 0.02;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  for (const double step_m : {3.0, 0.5}) {
    const std::vector<Eigen::Vector3d> path = straight_path(step_m);
    StageTimings timings;
    std::size_t hits = 0;
    std::size_t box_tests = 0;
    for (int run = 0; run < 300; ++run) {
      ScopedStageTimer timer(timings, "obstacles");
      const ObstacleDetection d = detect(scan, path);
      hits += d.points.size();
      box_tests += d.box_tests;
    }
    std::vector<double> ms;
    for (const auto& t : timings) ms.push_back(t.duration_ms);
    std::sort(ms.begin(), ms.end());
    WARN("path points " << path.size() << ", obstacle points " << hits / 300 << ", box tests "
                        << box_tests / 300 << " for " << scan.returns() << " returns: median "
                        << ms[ms.size() / 2] << " ms, p99 " << ms[ms.size() * 99 / 100] << " ms");
  }
}

}  // namespace
}  // namespace flisp::ugv

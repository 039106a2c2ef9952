// The corridor pass (corridor_points.h): four points at a time it keeps exactly
// the points of the point-by-point definition, in every layout; skipping the rows
// of an organized scan whose beam cannot reach the band keeps exactly the points
// of a full pass; the beam bound itself; the optimiser's distance loop
// (segment_neighbours.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/reference_paths.h"
#include "components/uav_planner/segment_neighbours.h"
#include "components/uav_planner/uav_planner_params.h"
#include "tests/uav_planner/sim_frames.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// The band plan() uses with the default parameters, over a floor at floor_z.
CorridorReach default_band(double floor_z) {
  CorridorReach band;
  band.uav_u_min = floor_z + 2.5;
  band.uav_u_max = floor_z + 5.0;
  band.lateral_reach_m = 2.5;
  band.corridor_radius_m = 1.2;
  return band;
}

void check_culled_equals_full(const char* world, double station, double heading) {
  const SimWorld sim(source_path(world));
  const SimWorld::Frame frame = sim.scan(station, heading, 1);
  ReferencePaths reference;
  build_reference_paths(frame.ugv.path_m, kUp, ReferenceParams{}, reference);
  PathGrid grid;
  grid.build(reference, 3.7, 1.0);
  const CorridorReach band = default_band(frame.floor_z_in_lidar_m);
  std::vector<CorridorPoint> full, culled;
  const CorridorScan all = gather_corridor_points(frame.view(), grid, kUp, band, full, false);
  const CorridorScan some = gather_corridor_points(frame.view(), grid, kUp, band, culled, true);
  CHECK(all.rows_skipped == 0);
  CHECK(some.rows_skipped > 0);          // the beams pointing down
  CHECK(some.rows_skipped < frame.view().rows);
  CHECK(some.non_finite <= all.non_finite);
  REQUIRE(culled.size() == full.size());
  for (std::size_t k = 0; k < full.size(); ++k) {
    CHECK(culled[k].point == full[k].point);
    CHECK(culled[k].segment == full[k].segment);
  }
}

// The header's definition, one point at a time in row-major order (Eigen's
// float dot products).
std::vector<CorridorPoint> point_by_point(const ugv::CloudView& cloud, const PathGrid& grid,
                                          const CorridorReach& reach, std::size_t& non_finite) {
  const Eigen::Vector3f up = kUp.cast<float>(), e1 = grid.e1().cast<float>(),
                        e2 = grid.e2().cast<float>();
  const float band_lo = static_cast<float>(reach.uav_u_min), band_hi = static_cast<float>(reach.uav_u_max);
  const float radius = static_cast<float>(reach.corridor_radius_m);
  const float lateral = static_cast<float>(reach.lateral_reach_m);
  std::vector<CorridorPoint> kept;
  non_finite = 0;
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    for (std::size_t c = 0; c < cloud.cols; ++c) {
      const Eigen::Vector3f p = cloud.at(r, c);
      const float u = p.dot(up);
      if (!(u >= band_lo - radius && u <= band_hi + radius)) {
        non_finite += !std::isfinite(u);
        continue;
      }
      const float a = p.dot(e1), b = p.dot(e2);
      const int segment = grid.segment_at(a, b);
      if (segment < 0) continue;
      const float dz = u < band_lo ? band_lo - u : (u > band_hi ? u - band_hi : 0.0f);
      const float beside = std::sqrt(std::max(0.0f, radius * radius - dz * dz));
      if (grid.horizontal_distance(segment, a, b) <= lateral + beside) kept.push_back({p, segment});
    }
  }
  return kept;
}

void check_same(const std::vector<CorridorPoint>& got, const std::vector<CorridorPoint>& expected) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    CHECK(got[k].point == expected[k].point);
    CHECK(got[k].segment == expected[k].segment);
  }
}

TEST_CASE("four points at a time: the point-by-point definition's points, in every layout",
          "[uav_planner]") {
  const SimWorld sim(source_path("config/worlds/straight_several_people.yaml"));
  const SimWorld::Frame frame = sim.scan(20.0, 0.0, 1);
  ReferencePaths reference;
  build_reference_paths(frame.ugv.path_m, kUp, ReferenceParams{}, reference);
  PathGrid grid;
  grid.build(reference, 3.7, 1.0);
  const CorridorReach band = default_band(frame.floor_z_in_lidar_m);
  const ugv::CloudView view = frame.view();
  std::size_t expected_non_finite = 0;
  const std::vector<CorridorPoint> expected = point_by_point(view, grid, band, expected_non_finite);
  REQUIRE(expected.size() > 100);  // the people
  REQUIRE(expected_non_finite > 100);
  std::vector<CorridorPoint> out;

  // The message's interleaved points (x, y, z consecutive): 16-byte loads.
  CHECK(gather_corridor_points(view, grid, kUp, band, out, false).non_finite == expected_non_finite);
  check_same(out, expected);

  // Planar arrays (strided loads), 1021 columns: the rows end in a partial block.
  const std::size_t cols = 1021;
  std::vector<float> x, y, z;
  std::vector<CorridorPoint> expected_planar;
  for (std::size_t r = 0; r < view.rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Eigen::Vector3f p = view.at(r, c);
      x.push_back(p.x());
      y.push_back(p.y());
      z.push_back(p.z());
    }
  }
  const ugv::CloudView planar = ugv::CloudView::planar(x.data(), y.data(), z.data(), view.rows, cols, true);
  std::size_t planar_non_finite = 0;
  const std::vector<CorridorPoint> expected_partial = point_by_point(planar, grid, band, planar_non_finite);
  CHECK(gather_corridor_points(planar, grid, kUp, band, out, false).non_finite == planar_non_finite);
  check_same(out, expected_partial);

  // x, y, z the last 12 bytes of each 16-byte point: a 16-byte load at the cloud's
  // last point would read past the buffer (which is sized exactly).
  std::vector<std::uint8_t> tight(view.rows * cols * 16);
  for (std::size_t i = 0; i < view.rows * cols; ++i) {
    const float xyz[3] = {x[i], y[i], z[i]};
    std::memcpy(tight.data() + 16 * i + 4, xyz, sizeof xyz);
  }
  const ugv::CloudView packed =
      ugv::CloudView::interleaved(tight.data(), 16, 16 * cols, 4, 8, 12, view.rows, cols, true);
  CHECK(gather_corridor_points(packed, grid, kUp, band, out, false).non_finite == planar_non_finite);
  check_same(out, expected_partial);
}

TEST_CASE("skipping rows keeps exactly the full pass's points on simulated sweeps",
          "[uav_planner]") {
  check_culled_equals_full("config/worlds/straight_several_people.yaml", 20.0, 0.0);
  check_culled_equals_full("config/worlds/sluice_gate.yaml", 39.0, 0.0);
  check_culled_equals_full("config/worlds/sluice_gate_reverse.yaml", 81.0, M_PI);
}

TEST_CASE("the beam bound: largest component along up over every azimuth", "[uav_planner]") {
  const double s = std::sin(0.1);
  CHECK(max_up_component({static_cast<float>(s), static_cast<float>(s)}, kUp) ==
        Approx(s).epsilon(1e-6));
  // A beam pointing 10 deg down still looks up when up is tilted 30 deg.
  const float down = static_cast<float>(std::sin(-10.0 * M_PI / 180.0));
  const Eigen::Vector3d tilted(std::sin(M_PI / 6.0), 0.0, std::cos(M_PI / 6.0));
  CHECK(max_up_component({down, down}, tilted) == Approx(std::sin(20.0 * M_PI / 180.0)));
  // An interval holding up's own elevation reaches 1.
  CHECK(max_up_component({-1.0f, 1.0f}, kUp) == Approx(1.0));
}

// An organized cloud of `rows` beams at the given elevations, 64 columns around.
struct BeamCloud {
  std::vector<float> x, y, z;
  std::size_t rows = 0, cols = 64;
  void add_row(double elevation_rad, double range_m) {
    for (std::size_t c = 0; c < cols; ++c) {
      const double az = 2.0 * M_PI * static_cast<double>(c) / static_cast<double>(cols);
      x.push_back(static_cast<float>(range_m * std::cos(elevation_rad) * std::cos(az)));
      y.push_back(static_cast<float>(range_m * std::cos(elevation_rad) * std::sin(az)));
      z.push_back(static_cast<float>(range_m * std::sin(elevation_rad)));
    }
    ++rows;
  }
  ugv::CloudView view(bool organized) const {
    return ugv::CloudView::planar(x.data(), y.data(), z.data(), organized ? rows : 1,
                                  organized ? cols : rows * cols, organized);
  }
};

TEST_CASE("sampled row elevation: one beam, or nothing when the samples disagree",
          "[uav_planner]") {
  BeamCloud cloud;
  cloud.add_row(-0.2, 5.0);
  cloud.add_row(0.3, 5.0);
  cloud.z[cloud.cols + 28] = 100.0f;  // row 1: sampled column 28 far off the cone
  const auto beam = sample_row_elevation(cloud.view(true), 0);
  REQUIRE(beam.has_value());
  CHECK(beam->sin_lo < std::sin(-0.2f));
  CHECK(beam->sin_hi > std::sin(-0.2f));
  CHECK(!sample_row_elevation(cloud.view(true), 1).has_value());
}

TEST_CASE("rows: skipped only when organized and their beam cannot reach the band",
          "[uav_planner]") {
  const std::vector<Eigen::Vector3d> ugv_path = {{0.0, 0.0, -1.0}, {20.0, 0.0, -1.0}};
  ReferencePaths reference;
  build_reference_paths(ugv_path, kUp, ReferenceParams{}, reference);
  PathGrid grid;
  grid.build(reference, 3.7, 1.0);
  const CorridorReach band = default_band(-1.0);  // lowest kept height: +0.3 m
  BeamCloud cloud;
  cloud.add_row(-0.3, 4.0);  // down: floor
  cloud.add_row(0.2, 6.0);   // up: 1.2 m high at 5.9 m, some in the corridor
  cloud.add_row(-0.1, 8.0);  // down
  std::vector<CorridorPoint> out;
  const CorridorScan organized = gather_corridor_points(cloud.view(true), grid, kUp, band, out);
  CHECK(organized.rows_skipped == 2);
  const std::size_t kept = out.size();
  CHECK(kept > 0);
  const CorridorScan flat = gather_corridor_points(cloud.view(false), grid, kUp, band, out);
  CHECK(flat.rows_skipped == 0);
  CHECK(out.size() == kept);
  // A band reaching below the LiDAR origin: every row can hold a kept point.
  const CorridorScan low = gather_corridor_points(cloud.view(true), grid, kUp, default_band(-3.0), out);
  CHECK(low.rows_skipped == 0);
}

TEST_CASE("segment distances: the same as the Vector3f formula, bit for bit", "[uav_planner]") {
  const std::vector<Eigen::Vector3d> ugv_path = {{0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}};
  ReferencePaths reference;
  build_reference_paths(ugv_path, kUp, ReferenceParams{}, reference);
  std::vector<Eigen::Vector3d> waypoints;
  for (const ReferencePoint& p : reference.points) waypoints.push_back(p.desired);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> along(0.0f, 10.0f), side(-3.0f, 3.0f), high(3.0f, 7.0f);
  std::vector<CorridorPoint> points;
  for (int k = 0; k < 203; ++k) {
    const Eigen::Vector3f p(along(rng), side(rng), high(rng));
    points.push_back({p, std::clamp(static_cast<int>(p.x()), 0, 9)});
  }
  SegmentNeighbours neighbours;
  neighbours.build(reference, waypoints, points, 2.5, 1.2);
  REQUIRE(neighbours.total() > 0);
  for (std::size_t j = 0; j + 1 < waypoints.size(); ++j) {
    const Eigen::Vector3d a = waypoints[j] + Eigen::Vector3d(0.0, 0.3, 0.0);
    const Eigen::Vector3d b = waypoints[j + 1];
    // The reference: every point the build keeps for j is in `points`; the
    // nearest of those kept equals nearest_distance(). Recompute over all of them
    // that pass the same reach test would duplicate build(); instead check the
    // result is one of the points' exact Vector3f distances and no kept one is nearer.
    const Eigen::Vector3f af = a.cast<float>(), ab = (b - a).cast<float>();
    float exact = INFINITY;
    bool matches = false;
    const double d = neighbours.nearest_distance(j, a, b);
    for (const CorridorPoint& c : points) {
      const Eigen::Vector3f ae = c.point - af;
      const float t = std::clamp(ae.dot(ab) / ab.squaredNorm(), 0.0f, 1.0f);
      const float d_sq = (ae - t * ab).squaredNorm();
      exact = std::min(exact, d_sq);
      matches = matches || std::sqrt(static_cast<double>(d_sq)) == d;
    }
    CHECK(matches);
    CHECK(d >= std::sqrt(static_cast<double>(exact)));
    // With `below_m`: the same distance when the nearest point is nearer, none when
    // it is clearly farther (at below_m itself, float rounding may go either way).
    for (const double below : {0.3, 1.2, d, std::nextafter(d, INFINITY), 10.0}) {
      const double capped = neighbours.nearest_distance(j, a, b, below);
      if (d < below) {
        CHECK(capped == d);
      } else if (d > below * (1.0 + 1e-5)) {
        CHECK(capped == INFINITY);
      } else {
        CHECK((capped == d || capped == INFINITY));
      }
    }
  }
}

}  // namespace
}  // namespace flisp::uav::test

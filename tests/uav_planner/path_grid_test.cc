// The path grid (path_grid.h): cells evaluated when first looked up hold the
// segments of rasterising every segment's box in path order (the definition,
// written out below), whatever the order of the lookups; the quarter-cell marks
// never drop a point within reach of its cell's segment; and the corridor pass
// keeps the same points from an organized sweep as from the same points given
// unorganized.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <utility>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/path_grid.h"
#include "components/uav_planner/reference_paths.h"
#include "tests/uav_planner/sim_frames.h"

namespace flisp::uav::test {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// The grid as one rasterisation pass: each segment in turn over the cells of its
// box inflated by reach + half a cell diagonal, a cell taking it when its centre
// is within that and nearer than the cell's best so far (kept as a float).
struct EagerGrid {
  Eigen::Vector2d lo;
  std::size_t cols = 0, rows = 0;
  std::vector<std::int32_t> cells;
};

EagerGrid rasterise(const ReferencePaths& reference, double reach_m, double cell_m, const PathGrid& grid) {
  const std::vector<ReferencePoint>& ref = reference.points;
  std::vector<Eigen::Vector2d> floor;
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const ReferencePoint& p : ref) {
    floor.emplace_back(p.floor.dot(grid.e1()), p.floor.dot(grid.e2()));
    lo = lo.cwiseMin(floor.back());
    hi = hi.cwiseMax(floor.back());
  }
  lo.array() -= reach_m + cell_m;
  hi.array() += reach_m + cell_m;
  EagerGrid out;
  out.lo = lo;
  out.cols = static_cast<std::size_t>(std::ceil((hi.x() - lo.x()) / cell_m));
  out.rows = static_cast<std::size_t>(std::ceil((hi.y() - lo.y()) / cell_m));
  out.cells.assign(out.cols * out.rows, -1);
  std::vector<float> best(out.cells.size(), std::numeric_limits<float>::infinity());
  const double keep = reach_m + 0.5 * std::sqrt(2.0) * cell_m;
  const std::size_t segments = ref.size() > 1 ? ref.size() - 1 : 1;
  for (std::size_t j = 0; j < segments; ++j) {
    const Eigen::Vector2d a = floor[j], b = floor[std::min(j + 1, ref.size() - 1)];
    const Eigen::Vector2d ab = b - a;
    const double length_sq = ab.squaredNorm();
    const Eigen::Vector2d box_lo = a.cwiseMin(b).array() - keep;
    const Eigen::Vector2d box_hi = a.cwiseMax(b).array() + keep;
    const auto c0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.x() - lo.x()) / cell_m)));
    const auto r0 = static_cast<std::size_t>(std::max(0.0, std::floor((box_lo.y() - lo.y()) / cell_m)));
    const auto c1 = std::min(out.cols, static_cast<std::size_t>(std::ceil((box_hi.x() - lo.x()) / cell_m)));
    const auto r1 = std::min(out.rows, static_cast<std::size_t>(std::ceil((box_hi.y() - lo.y()) / cell_m)));
    for (std::size_t r = r0; r < r1; ++r) {
      for (std::size_t c = c0; c < c1; ++c) {
        const Eigen::Vector2d centre = lo + cell_m * Eigen::Vector2d(c + 0.5, r + 0.5);
        const double t = length_sq > 0.0 ? std::clamp((centre - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
        const double d_sq = (a + t * ab - centre).squaredNorm();
        const std::size_t k = r * out.cols + c;
        if (d_sq <= keep * keep && d_sq < best[k]) {
          best[k] = static_cast<float>(d_sq);
          out.cells[k] = static_cast<std::int32_t>(j);
        }
      }
    }
  }
  return out;
}

std::vector<std::vector<Eigen::Vector3d>> test_paths() {
  std::vector<std::vector<Eigen::Vector3d>> paths;
  const auto arc = [](double turn_per_m, double length_m, double step_m) {
    std::vector<Eigen::Vector3d> path;
    Eigen::Vector3d p(0.0, 0.0, -1.1);
    double heading = 0.0;
    for (double s = 0.0; s <= length_m; s += step_m) {
      path.push_back(p);
      p += step_m * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
      heading += turn_per_m * step_m;
    }
    return path;
  };
  paths.push_back(arc(0.0, 50.0, 1.0));           // straight
  paths.push_back(arc(M_PI / 2.0 / 20.0, 45.0, 1.0));  // a 90 deg bend after 20 m
  paths.push_back(arc(M_PI / 6.0, 30.0, 0.7));     // hairpin: the path comes back beside itself
  paths.push_back({{0.0, 0.0, 0.0}, {0.3, 0.1, 0.0}});  // one short segment
  std::vector<Eigen::Vector3d> zigzag;
  for (int k = 0; k < 12; ++k) zigzag.emplace_back(3.0 * k, (k % 2) * 4.0, 0.0);
  paths.push_back(zigzag);
  return paths;
}

TEST_CASE("path grid: cells looked up in any order hold the rasterisation's segments",
          "[uav_planner]") {
  std::mt19937 rng(3);
  for (const double cell_m : {1.0, 0.5}) {
    for (const std::vector<Eigen::Vector3d>& path : test_paths()) {
      ReferencePaths reference;
      build_reference_paths(path, kUp, ReferenceParams{}, reference);
      PathGrid grid;
      grid.build(reference, 3.7, cell_m);
      const EagerGrid eager = rasterise(reference, 3.7, cell_m, grid);
      std::vector<std::size_t> order(eager.cells.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), rng);
      std::size_t in_reach = 0;
      for (const std::size_t k : order) {
        const Eigen::Vector2d centre =
            eager.lo + cell_m * Eigen::Vector2d(k % eager.cols + 0.5, k / eager.cols + 0.5);
        CHECK(grid.segment_at(static_cast<float>(centre.x()), static_cast<float>(centre.y())) ==
              eager.cells[k]);
        in_reach += eager.cells[k] >= 0;
      }
      CHECK(in_reach > 0);
      // Outside the grid's box: out of reach.
      CHECK(grid.segment_at(static_cast<float>(eager.lo.x()) - 0.5f, static_cast<float>(eager.lo.y())) == -1);
    }
  }
}

TEST_CASE("path grid: quarter cells never drop a point within reach of its cell's segment",
          "[uav_planner]") {
  constexpr double kReach = 3.7;
  std::mt19937 rng(5);
  for (const std::vector<Eigen::Vector3d>& path : test_paths()) {
    ReferencePaths reference;
    build_reference_paths(path, kUp, ReferenceParams{}, reference);
    PathGrid grid;
    grid.build(reference, kReach, 1.0);
    const EagerGrid eager = rasterise(reference, kReach, 1.0, grid);
    std::uniform_real_distribution<float> a(static_cast<float>(eager.lo.x()),
                                            static_cast<float>(eager.lo.x() + eager.cols));
    std::uniform_real_distribution<float> b(static_cast<float>(eager.lo.y()),
                                            static_cast<float>(eager.lo.y() + eager.rows));
    std::size_t dropped = 0, kept = 0;
    for (int n = 0; n < 20000; ++n) {
      const lanes::Floats pa{a(rng), a(rng), a(rng), a(rng)}, pb{b(rng), b(rng), b(rng), b(rng)};
      const lanes::Mask active{-1, 0, -1, -1};
      const lanes::Mask got = grid.segments_in_reach(pa, pb, active);
      for (std::size_t k = 0; k < lanes::kCount; ++k) {
        const int segment = grid.segment_at(pa[k], pb[k]);
        if (!active[k] || segment < 0) {
          CHECK(got[k] == -1);
          continue;
        }
        CHECK((got[k] == segment || got[k] == -1));
        const float distance = grid.horizontal_distance(segment, pa[k], pb[k]);
        if (distance <= kReach) {
          CHECK(got[k] == segment);
          ++kept;
        } else if (got[k] == -1) {
          CHECK(distance > kReach);
          ++dropped;
        }
      }
    }
    CHECK(kept > 0);
    CHECK(dropped > 0);  // the marks do reject points the 1 m cells hold
  }
}

TEST_CASE("corridor: an organized sweep and its points unorganized keep the same points",
          "[uav_planner]") {
  const std::pair<const char*, double> sweeps[] = {{"config/worlds/sluice_gate.yaml", 39.0},
                                                   {"config/worlds/straight_several_people.yaml", 20.0}};
  for (const auto& [world, station] : sweeps) {
    const SimWorld sim(source_path(world));
    const SimWorld::Frame frame = sim.scan(station, 0.0, 1);
    ReferencePaths reference;
    build_reference_paths(frame.ugv.path_m, kUp, ReferenceParams{}, reference);
    CorridorReach band;
    band.uav_u_min = frame.floor_z_in_lidar_m + 2.5;
    band.uav_u_max = frame.floor_z_in_lidar_m + 5.0;
    band.lateral_reach_m = 2.5;
    band.corridor_radius_m = 1.2;
    const ugv::CloudView organized = frame.view();
    REQUIRE(organized.row_step_bytes == organized.cols * organized.point_step_bytes);
    ugv::CloudView flat = organized;
    flat.rows = 1;
    flat.cols = organized.rows * organized.cols;
    flat.row_step_bytes = flat.cols * flat.point_step_bytes;
    flat.organized = false;
    // Separate grids: each pass evaluates the cells it looks up itself.
    PathGrid grid_a, grid_b;
    grid_a.build(reference, 3.7, 1.0);
    grid_b.build(reference, 3.7, 1.0);
    std::vector<CorridorPoint> from_organized, from_flat;
    const CorridorScan scan = gather_corridor_points(organized, grid_a, kUp, band, from_organized);
    gather_corridor_points(flat, grid_b, kUp, band, from_flat);
    CHECK(scan.rows_skipped > 0);
    CHECK(from_flat.size() > 100);  // the people, the gate's lintel
    REQUIRE(from_organized.size() == from_flat.size());
    for (std::size_t k = 0; k < from_flat.size(); ++k) {
      CHECK(from_organized[k].point == from_flat[k].point);
      CHECK(from_organized[k].segment == from_flat[k].segment);
    }
  }
}

}  // namespace
}  // namespace flisp::uav::test

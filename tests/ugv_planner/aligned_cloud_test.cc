// The aligned points stages 2-8 read (components/ugv_planner/aligned_cloud.h).
#include "components/ugv_planner/aligned_cloud.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace flisp::ugv {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Points {
  std::vector<float> x, y, z;
  void add(float px, float py, float pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
  CloudView view() const { return CloudView::planar(x.data(), y.data(), z.data(), 1, x.size(), false); }
};

// Distance from p to the polyline.
double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d d = path[k + 1] - path[k];
    const double t = std::clamp((p - path[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (path[k] + t * d)).norm());
  }
  return best;
}

TEST_CASE("make_aligned_cloud: range, behind, ceiling and band, rotated, with source indices",
          "[aligned]") {
  Points cloud;
  cloud.add(10.0f, 0.0f, -1.0f);   // 0: low
  cloud.add(10.0f, 0.0f, 5.0f);    // 1: band
  cloud.add(10.0f, 0.0f, 3.0f);    // 2: neither
  cloud.add(-3.0f, 0.0f, -1.0f);   // 3: behind
  cloud.add(0.1f, 0.0f, 0.0f);     // 4: closer than min range
  cloud.add(kNaN, 0.0f, -1.0f);    // 5: NaN
  cloud.add(40.0f, 1.0f, 1.5f);    // 6: low, under the ceiling risen with the grade
  AlignedRegion region;
  region.min_x_m = -0.5f;
  region.low_ceiling_at_origin_m = 0.0f;
  region.ceiling_grade = 0.1f;
  region.band_min_z_m = 4.0f;
  region.band_max_z_m = 6.0f;
  AlignedCloud out;
  make_aligned_cloud(cloud.view(), Eigen::Quaterniond::Identity(), region, InputCheckParams{}, out);
  REQUIRE(out.low.size() == 2);
  CHECK(out.low.source_index[0] == 0);
  CHECK(out.low.source_index[1] == 6);
  REQUIRE(out.band.size() == 1);
  CHECK(out.band.source_index[0] == 1);

  // A LiDAR turned 90 degrees left: its -y axis is the aligned x.
  const Eigen::Quaterniond aligned_from_lidar(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()));
  Points turned;
  turned.add(0.0f, 10.0f, -1.0f);
  make_aligned_cloud(turned.view(), aligned_from_lidar, region, InputCheckParams{}, out);
  REQUIRE(out.low.size() == 1);
  CHECK(out.low.x[0] == Approx(10.0f).margin(1e-5));
  CHECK(out.low.y[0] == Approx(0.0f).margin(1e-5));
  CHECK(out.band.size() == 0);
}

TEST_CASE("select_near_path keeps every point within the half-width of a bending path",
          "[aligned]") {
  // A path that bends left by 0.6 rad over 50 m, 0.5 m steps.
  std::vector<Eigen::Vector2d> path;
  double heading = 0.0;
  Eigen::Vector2d p(0.2, 0.0);
  for (int k = 0; k < 100; ++k) {
    path.push_back(p);
    heading += 0.006;
    p += 0.5 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> along(-3.0, 55.0), across(-8.0, 20.0);
  AlignedPoints all;
  std::vector<Eigen::Vector2d> xy;
  for (std::size_t i = 0; i < 20000; ++i) xy.emplace_back(along(random), across(random));
  all.x.resize(xy.size());
  all.y.resize(xy.size());
  all.z.assign(xy.size(), 0.0f);
  all.source_index.resize(xy.size());
  all.count = xy.size();
  for (std::size_t i = 0; i < xy.size(); ++i) {
    all.x[i] = static_cast<float>(xy[i].x());
    all.y[i] = static_cast<float>(xy[i].y());
    all.source_index[i] = static_cast<std::uint32_t>(i);
  }
  const double half_width = 1.5;
  AlignedPoints near;
  select_near_path(all, path, half_width, near);
  std::vector<bool> kept(xy.size(), false);
  for (std::size_t i = 0; i < near.size(); ++i) kept[near.source_index[i]] = true;
  std::size_t within = 0, far_kept = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const double d = distance_to_path(xy[i], path);
    // Beyond the ends the selection compares with the end cells: only test points
    // alongside the path.
    if (xy[i].x() < path.front().x() || xy[i].x() > path.back().x()) continue;
    if (d <= half_width - 1e-4) {
      ++within;
      CHECK(kept[i]);
    } else if (d > half_width + 3.0) {  // the cells are 1 m, with their neighbours
      far_kept += kept[i] ? 1 : 0;
    }
  }
  CHECK(within > 500);
  CHECK(far_kept == 0);
  CHECK(near.size() < xy.size() / 3);
}

TEST_CASE("select_near_path: too short a path or no points gives nothing", "[aligned]") {
  AlignedPoints all;
  all.x = {1.0f};
  all.y = {0.0f};
  all.z = {0.0f};
  all.source_index = {0};
  all.count = 1;
  AlignedPoints near;
  select_near_path(all, {Eigen::Vector2d(0.0, 0.0)}, 1.0, near);
  CHECK(near.size() == 0);
  select_near_path(AlignedPoints{}, {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}, 1.0, near);
  CHECK(near.size() == 0);
}

}  // namespace
}  // namespace flisp::ugv

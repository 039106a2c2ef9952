// Stage 6: the floor's elevation profile along the path (floor_projection.h).
#include "components/ugv_planner/floor_projection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSensorHeightM = 1.2;

std::vector<Eigen::Vector2d> straight_path(double y = 0.0, std::size_t n = 17) {
  std::vector<Eigen::Vector2d> path;
  for (std::size_t j = 0; j < n; ++j) path.emplace_back(1.5 + 3.0 * j, y);
  return path;
}

FloorProfile project(const CloudView& cloud, const std::vector<Eigen::Vector2d>& path,
                     const FloorProjectionParams& params = FloorProjectionParams{}) {
  return project_path_onto_floor(cloud, Eigen::Quaterniond::Identity(), path, params,
                                 InputCheckParams{});
}

// A floor z = height_m(x) in the frame of a level OS1-64 (rows x cols, beams evenly
// over +-16.6 deg), unbounded sideways, no walls or roof: the slopes, ramps and bumps
// that tunnel_scan.h cannot make. Rays are marched with a step that cannot overshoot
// a floor of grade at most max_grade, then bisected.
struct SyntheticFloor {
  std::function<double(double)> height_m;
  double max_grade = 0.1;
  std::vector<test::FloorHole> holes;  ///< x/y in the LiDAR frame
  double range_noise_m = 0.0;
  std::uint32_t seed = 7;
};

struct PlanarCloud {
  std::vector<float> x, y, z;
  std::size_t rows = 64;
  std::size_t cols = 1024;
  CloudView view() const { return CloudView::planar(x.data(), y.data(), z.data(), rows, cols, true); }
};

PlanarCloud scan_floor(const SyntheticFloor& floor) {
  PlanarCloud cloud;
  const std::size_t total = cloud.rows * cloud.cols;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.x.assign(total, nan);
  cloud.y.assign(total, nan);
  cloud.z.assign(total, nan);
  std::mt19937 random(floor.seed);
  std::normal_distribution<double> noise(0.0, floor.range_noise_m);
  const double half_fov = 16.6 * kPi / 180.0;
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    const double elevation = half_fov - 2.0 * half_fov * static_cast<double>(r) / (cloud.rows - 1);
    for (std::size_t c = 0; c < cloud.cols; ++c) {
      const double azimuth = 2.0 * kPi * static_cast<double>(c) / cloud.cols;
      const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      auto gap = [&](double t) { return t * d.z() - floor.height_m(t * d.x()); };
      double t = 0.8, previous = t;
      double hit = -1.0;
      while (t <= 120.0) {
        const double g = gap(t);
        if (g <= 0.0) {
          double lo = previous, hi = t;
          for (int i = 0; i < 60 && hi - lo > 1e-6; ++i) {
            const double mid = 0.5 * (lo + hi);
            (gap(mid) > 0.0 ? lo : hi) = mid;
          }
          hit = 0.5 * (lo + hi);
          break;
        }
        previous = t;
        t += std::max(g / (std::abs(d.z()) + floor.max_grade * std::abs(d.x()) + 1e-9), 1e-3);
      }
      if (hit < 0.0) continue;
      const Eigen::Vector3d p = hit * d;
      bool in_hole = false;
      for (const auto& hole : floor.holes) {
        in_hole = in_hole || (p.x() >= hole.x_min_m && p.x() <= hole.x_max_m &&
                              p.y() >= hole.y_min_m && p.y() <= hole.y_max_m);
      }
      if (in_hole) continue;
      const Eigen::Vector3d q =
          (hit + (floor.range_noise_m > 0.0 ? noise(random) : 0.0)) * d;
      const std::size_t i = r * cloud.cols + c;
      cloud.x[i] = static_cast<float>(q.x());
      cloud.y[i] = static_cast<float>(q.y());
      cloud.z[i] = static_cast<float>(q.z());
    }
  }
  return cloud;
}

// Largest |profile - truth| over the path's points in [x_min, x_max].
double worst_error_m(const FloorProfile& profile, const std::function<double(double)>& truth,
                     double x_min = -1e9, double x_max = 1e9) {
  double worst = 0.0;
  for (const auto& p : profile.path_m) {
    if (p.x() >= x_min && p.x() <= x_max) worst = std::max(worst, std::abs(p.z() - truth(p.x())));
  }
  for (const auto& s : profile.stations) {
    if (s.x_m >= x_min && s.x_m <= x_max) worst = std::max(worst, std::abs(s.z_m - truth(s.x_m)));
  }
  return worst;
}

const FloorStation& station_near(const FloorProfile& profile, double x_m) {
  const auto it = std::min_element(profile.stations.begin(), profile.stations.end(),
                                   [&](const FloorStation& a, const FloorStation& b) {
                                     return std::abs(a.x_m - x_m) < std::abs(b.x_m - x_m);
                                   });
  return *it;
}

TEST_CASE("flat floor: the profile is 1.2 m below the LiDAR along the whole path", "[floor]") {
  test::TunnelScanSpec spec;
  spec.range_noise_m = 0.02;
  spec.dropout_probability = 0.02;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const FloorProfile profile = project(scan.view(), straight_path());
  INFO(profile.reason);
  REQUIRE(profile.status == FloorProjectionStatus::ok);
  REQUIRE(profile.path_m.size() == 17);
  REQUIRE(profile.stations.size() == 97);  // 48 m at 0.5 m
  // Circular invert: within the 0.6 m band the floor is up to 3 cm higher than under
  // the axis; the floor layer's mean sits within about 1 cm of the bottom.
  CHECK(worst_error_m(profile, [](double) { return -kSensorHeightM; }) < 0.03);
  CHECK(profile.observed_stations >= 20);
  CHECK(profile.rejected_stations <= 2);
  // The floor is in view from about 4 m: the first stations are extrapolated.
  CHECK_FALSE(profile.stations.front().observed);
  CHECK(profile.stations.front().confidence < station_near(profile, 8.0).confidence);
  CHECK(station_near(profile, 8.0).confidence == Approx(1.0));
  CHECK(profile.longest_bridge_m < 15.0);
}

TEST_CASE("unorganized clouds and an offset path give the same floor", "[floor]") {
  test::TunnelScanSpec spec;
  spec.lateral_offset_m = 1.0;     // the LiDAR (and the path) 1 m left of the axis,
  spec.flat_floor_height_m = 1.0;  // over a flat floor (a round invert is not level)
  const test::TunnelScan scan = test::unorganized(test::make_tunnel_scan(spec), 3);
  const FloorProfile profile = project(scan.view(), straight_path(0.0));
  REQUIRE(profile.status == FloorProjectionStatus::ok);
  CHECK(worst_error_m(profile, [](double) { return -kSensorHeightM; }) < 0.03);
}

TEST_CASE("sloped floors: the profile follows the grade within 3 cm", "[floor]") {
  for (const double grade : {0.05, -0.04, 0.08}) {
    SyntheticFloor floor;
    floor.height_m = [grade](double x) { return -kSensorHeightM + grade * x; };
    floor.range_noise_m = 0.02;
    const PlanarCloud cloud = scan_floor(floor);
    const FloorProfile profile = project(cloud.view(), straight_path());
    INFO("grade " << grade << ": " << profile.reason);
    REQUIRE(profile.has_profile());
    CHECK(worst_error_m(profile, floor.height_m) < 0.03);
    // A single line through the prototype's x in [-5, -3] m could not see this at all;
    // the slope at the far end is the floor's.
    const double far_slope = (profile.path_m[16].z() - profile.path_m[12].z()) /
                             (profile.path_m[16].x() - profile.path_m[12].x());
    CHECK(far_slope == Approx(grade).margin(0.005));
  }
}

TEST_CASE("a ramp and a bump are followed: 10 cm at the corners, 5 cm beyond", "[floor]") {
  SyntheticFloor floor;
  // Level, a 0.12 m high bump (Gaussian, sigma 1 m) at 9 m, then a 10 % ramp up
  // 0.3 m from 20 to 23 m, level after it.
  floor.height_m = [](double x) {
    const double bump = 0.12 * std::exp(-0.5 * (x - 9.0) * (x - 9.0));
    const double ramp = 0.1 * std::clamp(x - 20.0, 0.0, 3.0);
    return -kSensorHeightM + bump + ramp;
  };
  floor.max_grade = 0.12;
  floor.range_noise_m = 0.02;
  const PlanarCloud cloud = scan_floor(floor);
  const FloorProfile profile = project(cloud.view(), straight_path());
  INFO(profile.reason);
  REQUIRE(profile.has_profile());
  // The smoothing length at 20 m is 6 m (0.3 x range), which rounds the ramp's corners.
  CHECK(worst_error_m(profile, floor.height_m, 0.0, 40.0) < 0.10);
  CHECK(worst_error_m(profile, floor.height_m, 26.0, 40.0) < 0.05);
  CHECK(worst_error_m(profile, floor.height_m, 0.0, 18.0) < 0.04);
  CHECK(station_near(profile, 9.0).z_m == Approx(floor.height_m(9.0)).margin(0.04));
  CHECK(profile.rejected_stations == 0);  // a bump of floor is not an obstacle
  CHECK(station_near(profile, 30.0).z_m == Approx(-kSensorHeightM + 0.3).margin(0.03));
}

TEST_CASE("holes in the floor are bridged by the profile", "[floor]") {
  SECTION("level floor, water from 12 to 22 m") {
    test::TunnelScanSpec spec;
    spec.holes.push_back({12.0, 22.0, -2.0, 2.0});
    const FloorProfile profile = project(test::make_tunnel_scan(spec).view(), straight_path());
    INFO(profile.reason);
    REQUIRE(profile.status == FloorProjectionStatus::ok);
    const FloorStation& middle = station_near(profile, 17.0);
    CHECK_FALSE(middle.observed);
    CHECK(middle.z_m == Approx(-kSensorHeightM).margin(0.03));
    CHECK(middle.confidence < 0.5);
    CHECK(middle.confidence > 0.0);
    CHECK(profile.longest_bridge_m >= 10.0);
  }
  SECTION("sloped floor, a hole from 20 to 30 m: bridged along the slope") {
    SyntheticFloor floor;
    floor.height_m = [](double x) { return -kSensorHeightM + 0.05 * x; };
    floor.holes.push_back({20.0, 30.0, -3.0, 3.0});
    const PlanarCloud cloud = scan_floor(floor);
    const FloorProfile profile = project(cloud.view(), straight_path());
    INFO(profile.reason);
    REQUIRE(profile.has_profile());
    CHECK_FALSE(station_near(profile, 25.0).observed);
    CHECK(worst_error_m(profile, floor.height_m) < 0.04);
  }
  SECTION("a gap longer than max_bridge_length_m makes the profile sparse") {
    test::TunnelScanSpec spec;
    spec.holes.push_back({8.0, 30.0, -2.0, 2.0});
    const FloorProfile profile = project(test::make_tunnel_scan(spec).view(), straight_path());
    REQUIRE(profile.status == FloorProjectionStatus::sparse);
    CHECK(profile.longest_bridge_m > 15.0);
    CHECK_THAT(profile.reason, Catch::Contains("exceeds max_bridge_length_m = 15 m"));
    CHECK(profile.path_m.size() == 17);
    CHECK(station_near(profile, 19.0).z_m == Approx(-kSensorHeightM).margin(0.08));
  }
}

TEST_CASE("people standing on the path do not lift the profile", "[floor]") {
  test::TunnelScanSpec spec;
  spec.people.push_back({10.0, 0.0});
  spec.people.push_back({10.6, 0.3});
  spec.people.push_back({25.0, 0.2});
  spec.range_noise_m = 0.02;
  const FloorProfile profile = project(test::make_tunnel_scan(spec).view(), straight_path());
  INFO(profile.reason);
  // The people (1.8 m, taller than the LiDAR) hide the band behind them: the shadow is
  // bridged, and its length makes the profile sparse.
  REQUIRE(profile.status == FloorProjectionStatus::sparse);
  CHECK(worst_error_m(profile, [](double) { return -kSensorHeightM; }) < 0.04);
  // Averaging all returns in the band instead would put the floor near the people's waist.
  const FloorStation& at_person = station_near(profile, 10.0);
  CHECK(at_person.z_m == Approx(-kSensorHeightM).margin(0.04));
}

TEST_CASE("a person where the floor is out of view is not floor", "[floor]") {
  // A person 2.6 m ahead, on the path, where the beams do not reach the floor (a
  // level OS1-64 1.2 m up first sees it 4 m ahead): the bucket holds only the
  // person's side, whose lowest layer sits above the floor. Taken as floor, it
  // tilted the profile's start 0.2-0.7 m up in the closed loop.
  test::TunnelScanSpec spec;
  spec.people.push_back({2.6, 0.1});
  std::vector<Eigen::Vector2d> path;
  for (double x = 0.0; x <= 48.0; x += 3.0) path.emplace_back(x, 0.0);
  const FloorProfile profile = project(test::make_tunnel_scan(spec).view(), path);
  REQUIRE(profile.has_profile());
  const FloorStation& at_person = station_near(profile, 2.5);
  CHECK(at_person.floor_points > 0);  // its lowest layer ...
  CHECK_FALSE(at_person.observed);    // ... holds a small part of the bucket: not floor
  CHECK(profile.stations.front().z_m == Approx(-kSensorHeightM).margin(0.05));
  // Counted as floor (no fraction required), the person lifts the profile's start.
  FloorProjectionParams any_layer;
  any_layer.min_floor_layer_fraction = 0.0;
  const FloorProfile lifted = project(test::make_tunnel_scan(spec).view(), path, any_layer);
  REQUIRE(lifted.has_profile());
  CHECK(lifted.stations.front().z_m > -kSensorHeightM + 0.1);
}

TEST_CASE("too little floor along the path is a status, not a guess", "[floor]") {
  SECTION("no floor return near the path") {
    test::TunnelScanSpec spec;
    spec.holes.push_back({-10.0, 200.0, -3.0, 3.0});
    const FloorProfile profile = project(test::make_tunnel_scan(spec).view(), straight_path());
    CHECK(profile.status == FloorProjectionStatus::too_little_floor);
    CHECK_FALSE(profile.has_profile());
    CHECK(profile.path_m.empty());
    CHECK_THAT(profile.reason, Catch::StartsWith("floor projection: 0 of 97 stations"));
    CHECK_THAT(profile.reason, Catch::Contains("need 4 stations over 2 m"));
  }
  SECTION("floor seen over less than min_observed_span_m") {
    SyntheticFloor floor;
    floor.height_m = [](double) { return -kSensorHeightM; };
    floor.holes.push_back({-200.0, 9.0, -3.0, 3.0});
    floor.holes.push_back({10.0, 200.0, -3.0, 3.0});
    const PlanarCloud cloud = scan_floor(floor);
    FloorProjectionParams params;
    params.min_observed_span_m = 3.0;
    const FloorProfile profile = project(cloud.view(), straight_path(), params);
    CHECK(profile.status == FloorProjectionStatus::too_little_floor);
    CHECK_THAT(profile.reason, Catch::Contains("need 4 stations over 3 m"));
  }
  SECTION("an empty cloud") {
    const FloorProfile profile = project(CloudView{}, straight_path());
    CHECK(profile.status == FloorProjectionStatus::too_little_floor);
  }
}

TEST_CASE("bad paths and parameters are rejected with the reason", "[floor]") {
  const test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
  auto path = straight_path();
  path[5].x() = path[4].x();
  FloorProfile profile = project(scan.view(), path);
  CHECK(profile.status == FloorProjectionStatus::invalid_input);
  CHECK_THAT(profile.reason, Catch::Contains("path x must increase strictly, but point 5"));
  CHECK(project(scan.view(), {Eigen::Vector2d(1.0, 0.0)}).status ==
        FloorProjectionStatus::invalid_input);

  FloorProjectionParams params;
  CHECK(params.validate().empty());
  params.station_spacing_m = -1.0;
  CHECK(params.validate() == "floor_projection.station_spacing_m = -1 is outside (0, 10] m");
  params = FloorProjectionParams{};
  params.huber_threshold_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(params.validate(), Catch::StartsWith("floor_projection.huber_threshold_m = nan"));
  params = FloorProjectionParams{};
  params.min_observed_stations = 1;
  CHECK(params.validate() == "floor_projection.min_observed_stations = 1 is outside [2, 100000]");
  profile = project(scan.view(), straight_path(), params);
  CHECK(profile.status == FloorProjectionStatus::invalid_input);

  const Eigen::Quaterniond not_unit(2.0, 0.0, 0.0, 0.0);
  profile = project_path_onto_floor(scan.view(), not_unit, straight_path(),
                                    FloorProjectionParams{}, InputCheckParams{});
  CHECK(profile.status == FloorProjectionStatus::invalid_input);
  CHECK_THAT(profile.reason, Catch::Contains("unit quaternion"));
}

TEST_CASE("a pitched LiDAR: the frame rotation levels the floor", "[floor]") {
  test::TunnelScanSpec spec;
  spec.pitch_rad = 0.05;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  const Eigen::Quaterniond level_from_lidar(scan.world_from_lidar.linear());
  const FloorProfile levelled = project_path_onto_floor(
      scan.view(), level_from_lidar, straight_path(), FloorProjectionParams{}, InputCheckParams{});
  REQUIRE(levelled.status == FloorProjectionStatus::ok);
  CHECK(worst_error_m(levelled, [](double) { return -kSensorHeightM; }) < 0.03);
  // Without it the floor seen from the LiDAR frame falls away at the pitch's grade.
  const FloorProfile raw = project(scan.view(), straight_path());
  REQUIRE(raw.has_profile());
  const double slope = (raw.path_m[12].z() - raw.path_m[4].z()) /
                       (raw.path_m[12].x() - raw.path_m[4].x());
  CHECK(std::abs(slope) == Approx(std::tan(0.05)).margin(0.01));
}

// Timing on one 64 x 1024 scan; hidden: run with `ugv_floor_projection_test "[timing]"`.
TEST_CASE("timing on a 64 x 1024 scan", "[.][timing]") {
  test::TunnelScanSpec spec;
  spec.range_noise_m = 0.02;
  spec.dropout_probability = 0.02;
  spec.yaw_rad = 0.05;
  const test::TunnelScan scan = test::make_tunnel_scan(spec);
  std::vector<double> ms;
  for (int run = 0; run < 300; ++run) {
    const auto start = std::chrono::steady_clock::now();
    const FloorProfile profile = project(scan.view(), straight_path());
    const auto stop = std::chrono::steady_clock::now();
    REQUIRE(profile.has_profile());
    ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  std::sort(ms.begin(), ms.end());
  WARN("floor projection, 300 runs: median " << ms[ms.size() / 2] << " ms, p99 "
                                             << ms[ms.size() * 99 / 100] << " ms");
}

}  // namespace
}  // namespace flisp::ugv

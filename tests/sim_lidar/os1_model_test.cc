// The simulated OS1-64 against analytic answers in meshes with known geometry.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include <Eigen/Geometry>

#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_model.h"
#include "tests/sim_lidar/cloud_reading.h"
#include "tests/sim_lidar/test_meshes.h"

namespace flisp::sim::test {
namespace {

constexpr double kRadius = 6.5;
constexpr int kSides = 720;
constexpr double kDeg = M_PI / 180.0;
constexpr int64_t kStart = 1'000'000'000'000;  // 1000 s

const RayCaster& tube_caster() {
  static const RayCaster caster(tube(kRadius, -300.0, 300.0, kSides));
  return caster;
}

Os1Config noiseless() {
  Os1Config config;
  config.noise_near_m = 0.0;
  config.noise_far_m = 0.0;
  return config;
}

VehicleMotion standing_at(const Eigen::Vector3d& position) {
  VehicleMotion vehicle;
  vehicle.pose.translation() = position;
  vehicle.stamp_ns = kStart;
  return vehicle;
}

// Exact distance from o (inside) along unit d to the circle y^2 + z^2 = R^2.
double chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double radius) {
  const double a = d.y() * d.y() + d.z() * d.z();
  const double b = o.y() * d.y() + o.z() * d.z();
  const double c = o.y() * o.y() + o.z() * o.z() - radius * radius;
  return (-b + std::sqrt(b * b - a * c)) / a;
}

// Tolerance on a range: the mm quantisation plus the inscribed polygon's
// deviation from the circle, magnified at grazing incidence: divided by the
// sine of the angle between the ray and the wall where it meets it.
double range_tolerance(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double range) {
  const Eigen::Vector3d p = o + d * range;
  const double sin_grazing = std::abs(Eigen::Vector3d(0.0, p.y(), p.z()).normalized().dot(d));
  return 0.0006 + (polygon_error(kRadius, kSides) + 1e-6) / sin_grazing;
}

TEST_CASE("every beam meets the wall of a circular tunnel at the exact chord", "[sim_lidar]") {
  Os1Config config = noiseless();
  config.mount.translation() = Eigen::Vector3d(0.1, 0.0, 1.2);
  config.mount.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Os1Model model(config);
  const Eigen::Vector3d base(0.0, 1.5, -4.0);  // off the axis: every chord differs
  const Os1Scan scan = model.scan(tube_caster(), {}, standing_at(base), kStart, 0);
  REQUIRE(scan.beams == 64);
  REQUIRE(scan.columns == 1024);
  const Eigen::Vector3d origin = base + config.mount.translation();
  int valid = 0, beyond = 0;
  for (int m = 0; m < scan.columns; ++m) {
    for (int b = 0; b < scan.beams; ++b) {
      const Eigen::Vector3d d_lidar = model.direction(b, m).cast<double>();
      const Eigen::Vector3d d = config.mount.linear() * d_lidar;
      const double expected = chord(origin, d, kRadius);
      const Os1Return& pixel = scan.at(b, m);
      INFO("beam " << b << " measurement " << m << " expected " << expected);
      const double tolerance = range_tolerance(origin, d, expected);
      if (expected > 120.0 + tolerance) {
        CHECK_FALSE(pixel.valid());
        CHECK(std::isnan(pixel.point.x()));
        ++beyond;
        continue;
      }
      if (expected > 119.9) continue;  // at the limit, either is right
      REQUIRE(pixel.valid());
      CHECK(pixel.range_mm * 0.001 == Approx(expected).margin(tolerance));
      CHECK((pixel.point.cast<double>() - d_lidar * pixel.range_mm * 0.001).norm() < 2e-7 * expected + 1e-6);
      ++valid;
    }
  }
  CHECK(valid > 60000);
  CHECK(beyond > 0);  // the near-horizontal beams along the axis see nothing within 120 m
}

TEST_CASE("a gate: rays through its opening pass, the others stop at its station", "[sim_lidar]") {
  TriangleMesh mesh = tube(kRadius, -300.0, 300.0, kSides);
  // Slab x in [20, 20.5] across the tunnel with an opening y in [-2, 2], z in [-3, 1].
  append(mesh, box({20.0, -7.0, -7.0}, {20.5, -2.0, 7.0}, Surface::kGate));
  append(mesh, box({20.0, 2.0, -7.0}, {20.5, 7.0, 7.0}, Surface::kGate));
  append(mesh, box({20.0, -2.0, 1.0}, {20.5, 2.0, 7.0}, Surface::kGate));
  append(mesh, box({20.0, -2.0, -7.0}, {20.5, 2.0, -3.0}, Surface::kGate));
  const RayCaster caster(mesh);
  const Os1Model model(noiseless());
  const Os1Scan scan = model.scan(caster, {}, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
  int through = 0, stopped = 0;
  for (int m = 0; m < scan.columns; ++m) {
    for (int b = 0; b < scan.beams; ++b) {
      const Eigen::Vector3d d = model.direction(b, m).cast<double>();
      if (d.x() <= 0.0) continue;
      const double t_gate = 20.0 / d.x();
      const Eigen::Vector3d p = d * t_gate;  // where the ray crosses the gate's face
      const Eigen::Vector3d q = d * (20.5 / d.x());  // and its back face
      const double wall = chord(Eigen::Vector3d::Zero(), d, kRadius);
      if (wall < t_gate + 1.0 || std::hypot(p.y(), p.z()) > kRadius - 0.05) continue;
      auto opening = [](const Eigen::Vector3d& x) {
        return std::abs(x.y()) < 2.0 - 0.02 && x.z() > -3.0 + 0.02 && x.z() < 1.0 - 0.02;
      };
      const bool in_opening = opening(p) && opening(q);
      const bool in_slab = std::abs(p.y()) > 2.0 + 0.02 || p.z() < -3.0 - 0.02 || p.z() > 1.0 + 0.02;
      const Os1Return& pixel = scan.at(b, m);
      INFO("beam " << b << " measurement " << m);
      if (in_opening && wall < 119.0) {
        REQUIRE(pixel.valid());
        CHECK(pixel.range_mm * 0.001 == Approx(wall).margin(range_tolerance(Eigen::Vector3d::Zero(), d, wall)));
        CHECK(pixel.reflectivity == 25);  // the lining
        ++through;
      } else if (in_slab) {
        REQUIRE(pixel.valid());
        CHECK(pixel.range_mm * 0.001 == Approx(t_gate).margin(0.001));
        CHECK(pixel.reflectivity == 50);  // painted steel
        ++stopped;
      }
    }
  }
  CHECK(through > 100);
  CHECK(stopped > 1000);
}

TEST_CASE("a person's silhouette spans 2 asin(r/d) in the same destaggered columns of every row",
          "[sim_lidar]") {
  const Os1Model model(noiseless());
  const double distance = 5.0, radius = 0.25;
  DynamicScene scene;
  scene.people.push_back(Cylinder{{distance, 0.0, -1.0}, radius, 1.8});  // z from -1 to 0.8
  const Os1Scan scan = model.scan(tube_caster(), scene, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
  const msg::PointCloud cloud =
      to_point_cloud(scan, model.config().beams.destagger_shifts(1024), "os_lidar");
  const double expected_columns = 2.0 * std::asin(radius / distance) / (2.0 * M_PI) * 1024;
  std::set<uint32_t> first_columns;
  int rows_checked = 0;
  for (uint32_t row = 0; row < 64; ++row) {
    const double altitude = model.config().beams.altitudes_deg[row] * kDeg;
    // Rows whose rays meet the cylinder well between its bottom and top.
    if (distance * std::tan(altitude) < -0.9 || distance * std::tan(altitude) > 0.7) continue;
    std::vector<uint32_t> hit_columns;
    for (uint32_t col = 0; col < 1024; ++col) {
      const uint32_t range_mm = field_at<uint32_t>(cloud, row, col, "range");
      if (range_mm != 0 && range_mm < 6000) hit_columns.push_back(col);
    }
    INFO("row " << row);
    REQUIRE(!hit_columns.empty());
    CHECK(std::abs(static_cast<double>(hit_columns.size()) - expected_columns) <= 1.0);
    // Contiguous (around the wrap at column 1023 -> 0).
    uint32_t gaps = 0;
    for (std::size_t i = 1; i < hit_columns.size(); ++i) gaps += hit_columns[i] != hit_columns[i - 1] + 1;
    CHECK(gaps <= 1);
    first_columns.insert(hit_columns.front());
    ++rows_checked;
  }
  CHECK(rows_checked > 20);
  // Destaggered: the person stands in the same columns whatever the beam's azimuth offset.
  CHECK(first_columns.size() <= 2);
}

TEST_CASE("range noise has the modelled sigma: 1.5 cm near and head-on, growing to 3 cm",
          "[sim_lidar]") {
  const Os1Config config;  // default noise
  const Os1Model model(config);
  CHECK(model.range_sigma_m(0.0, 1.0) == Approx(0.015));
  CHECK(model.range_sigma_m(120.0, 1.0) == Approx(0.03));
  CHECK(model.range_sigma_m(3.0, 0.0) == Approx(0.03));
  CHECK(model.range_sigma_m(60.0, 1.0) == Approx(0.0225));
  // On the tunnel's axis every return meets the wall at incidence = altitude.
  double sum = 0.0, sum_squares = 0.0;
  int n = 0;
  for (uint64_t index = 0; index < 4; ++index) {
    const Os1Scan scan = model.scan(tube_caster(), {}, standing_at(Eigen::Vector3d::Zero()), kStart, index);
    for (int m = 0; m < scan.columns; ++m) {
      for (int b = 0; b < scan.beams; ++b) {
        const Eigen::Vector3d d = model.direction(b, m).cast<double>();
        const double expected = chord(Eigen::Vector3d::Zero(), d, kRadius);
        if (expected > 100.0 || !scan.at(b, m).valid()) continue;
        const double cos_incidence = std::hypot(d.y(), d.z());
        const double z = (scan.at(b, m).range_mm * 0.001 - expected) /
                         model.range_sigma_m(expected, cos_incidence);
        sum += z;
        sum_squares += z * z;
        ++n;
      }
    }
  }
  REQUIRE(n > 200000);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_squares / n - mean * mean);
  CHECK(std::abs(mean) < 0.01);
  CHECK(sigma == Approx(1.0).margin(0.02));
}

TEST_CASE("dropouts remove the configured fraction of returns", "[sim_lidar]") {
  Os1Config config = noiseless();
  const Os1Model all(config);
  config.dropout_probability = 0.1;
  const Os1Model dropping(config);
  int kept = 0, possible = 0;
  for (uint64_t index = 0; index < 3; ++index) {
    const auto vehicle = standing_at(Eigen::Vector3d::Zero());
    const Os1Scan reference = all.scan(tube_caster(), {}, vehicle, kStart, index);
    const Os1Scan scan = dropping.scan(tube_caster(), {}, vehicle, kStart, index);
    for (std::size_t i = 0; i < scan.returns.size(); ++i) {
      if (!reference.returns[i].valid()) continue;
      ++possible;
      if (scan.returns[i].valid()) {
        ++kept;
        CHECK(scan.returns[i].range_mm == reference.returns[i].range_mm);
      }
    }
  }
  CHECK(1.0 - static_cast<double>(kept) / possible == Approx(0.1).margin(0.004));
}

TEST_CASE("water returns nothing; the same patch as floor does", "[sim_lidar]") {
  for (const Surface surface : {Surface::kWater, Surface::kFloor}) {
    TriangleMesh mesh = tube(kRadius, -300.0, 300.0, kSides);
    append(mesh, rectangle(-2.0, 2.0, 12.0, -3.0, 3.0, surface));
    const RayCaster caster(mesh);
    const Os1Model model(noiseless());
    const Os1Scan scan = model.scan(caster, {}, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
    int on_patch = 0;
    for (int m = 0; m < scan.columns; ++m) {
      for (int b = 0; b < scan.beams; ++b) {
        const Eigen::Vector3d d = model.direction(b, m).cast<double>();
        if (d.z() >= 0.0) continue;
        const Eigen::Vector3d p = d * (-2.0 / d.z());
        if (p.x() < 2.1 || p.x() > 11.9 || std::abs(p.y()) > 2.9) continue;
        ++on_patch;
        INFO("beam " << b << " measurement " << m);
        if (surface == Surface::kWater) {
          CHECK_FALSE(scan.at(b, m).valid());
        } else {
          REQUIRE(scan.at(b, m).valid());
          CHECK(scan.at(b, m).range_mm * 0.001 == Approx(p.norm()).margin(0.001));
        }
      }
    }
    CHECK(on_patch > 500);
  }
}

TEST_CASE("the vehicle's own body blinds the rays that meet it", "[sim_lidar]") {
  Os1Config config = noiseless();
  config.mount.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  config.body_centre = Eigen::Vector3d(-0.2, 0.0, 0.45);
  config.body_half_extents = Eigen::Vector3d(0.55, 0.4, 0.45);  // top at 0.9 m
  const Os1Model model(config);
  const Os1Scan scan = model.scan(tube_caster(), {}, standing_at({0.0, 0.0, -3.0}), kStart, 0);
  int blinded = 0;
  for (int m = 0; m < scan.columns; ++m) {
    for (int b = 0; b < scan.beams; ++b) {
      const Eigen::Vector3d d = model.direction(b, m).cast<double>();
      bool meets_top = false;
      if (d.z() < 0.0) {  // where the ray crosses the top of the box, 0.1 m below the LiDAR
        const Eigen::Vector3d p = Eigen::Vector3d(0, 0, 1.0) + d * (-0.1 / d.z());
        meets_top = std::abs(p.x() + 0.2) < 0.55 && std::abs(p.y()) < 0.4;
      }
      INFO("beam " << b << " measurement " << m);
      if (meets_top) {
        CHECK_FALSE(scan.at(b, m).valid());
        ++blinded;
      } else if (d.z() < -0.05) {
        CHECK(scan.at(b, m).valid());  // the floor-side wall, clear of the body
      }
    }
  }
  CHECK(blinded > 1000);

  config.mount.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  CHECK_THROWS_WITH(Os1Model(config), Catch::Contains("inside the vehicle's body box"));
}

TEST_CASE("returns nearer than 0.8 m are none, and hide what lies behind them", "[sim_lidar]") {
  const Os1Model model(noiseless());
  const RayCaster narrow(tube(0.6, -10.0, 10.0, 360));
  const Os1Scan scan = model.scan(narrow, {}, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
  int near = 0, far = 0;
  for (int m = 0; m < scan.columns; ++m) {
    for (int b = 0; b < scan.beams; ++b) {
      const Eigen::Vector3d d = model.direction(b, m).cast<double>();
      const double wall = chord(Eigen::Vector3d::Zero(), d, 0.6);
      INFO("beam " << b << " measurement " << m << " wall at " << wall);
      if (wall < 0.79) {
        CHECK_FALSE(scan.at(b, m).valid());
        ++near;
      } else if (wall > 0.81 && wall * std::abs(d.x()) < 9.5) {
        CHECK(scan.at(b, m).valid());
        ++far;
      }
    }
  }
  CHECK(near > 10000);
  CHECK(far > 1000);

  DynamicScene scene;
  scene.people.push_back(Cylinder{{0.5, 0.0, -1.0}, 0.2, 1.8});
  const Os1Scan hidden = model.scan(tube_caster(), scene, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
  const Eigen::Vector3d ahead = model.direction(32, 0).cast<double>();  // near-horizontal, azimuth 3 deg
  REQUIRE(ahead.x() > 0.99);
  CHECK_FALSE(hidden.at(32, 0).valid());
}

TEST_CASE("columns are staggered in the scan and destaggered in the cloud", "[sim_lidar]") {
  for (const int columns : {1024, 2048}) {
    Os1Config config = noiseless();
    config.columns = columns;
    const Os1Model model(config);
    const std::vector<int> shifts = config.beams.destagger_shifts(columns);
    CHECK(shifts[0] == 0);
    CHECK(shifts[1] == 6 * columns / 1024);
    CHECK(shifts[2] == 12 * columns / 1024);
    CHECK(shifts[3] == 18 * columns / 1024);
    const Os1Scan scan = model.scan(tube_caster(), {}, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
    const msg::PointCloud cloud = to_point_cloud(scan, shifts, "os_lidar");
    REQUIRE(cloud.height() == 64);
    REQUIRE(cloud.width() == static_cast<uint32_t>(columns));
    const double column_rad = 2.0 * M_PI / columns;
    for (uint32_t row = 0; row < 64; ++row) {
      for (uint32_t col = 0; col < cloud.width(); col += 7) {
        const float x = field_at<float>(cloud, row, col, "x");
        const float y = field_at<float>(cloud, row, col, "y");
        if (std::isnan(x)) continue;
        // Every row of a column at the same (clockwise) azimuth: the column's encoder
        // angle plus the largest azimuth offset.
        const double azimuth = std::atan2(-y, x);
        const double expected = col * column_rad + 3.164 * kDeg;
        INFO("row " << row << " col " << col);
        CHECK(std::remainder(azimuth - expected, 2.0 * M_PI) == Approx(0.0).margin(0.05 * column_rad));
        CHECK(field_at<uint16_t>(cloud, row, col, "ring") == row);
        const int m = static_cast<int>((col + static_cast<uint32_t>(shifts[row])) % cloud.width());
        CHECK(field_at<uint32_t>(cloud, row, col, "t") == scan.column_offset_ns[static_cast<std::size_t>(m)]);
        CHECK(field_at<uint32_t>(cloud, row, col, "range") == scan.at(static_cast<int>(row), m).range_mm);
      }
    }
    // In the staggered scan, beam b at measurement m points at encoder + its own offset.
    const Eigen::Vector3f d = model.direction(3, 100);
    CHECK(std::atan2(-d.y(), d.x()) == Approx(100 * column_rad - 3.164 * kDeg).margin(1e-6));
    CHECK(scan.column_offset_ns.back() == std::llround(0.1e9 * (columns - 1) / columns));
  }
}

TEST_CASE("the cloud's layout: fields, sizes, NaN for no return, stamp and frame", "[sim_lidar]") {
  Os1Config config = noiseless();
  config.dropout_probability = 0.2;
  const Os1Model model(config);
  const Os1Scan scan = model.scan(tube_caster(), {}, standing_at(Eigen::Vector3d::Zero()), kStart, 0);
  const msg::PointCloud cloud = to_point_cloud(scan, config.beams.destagger_shifts(1024), "os_lidar");
  CHECK(cloud.header().frame_id() == "os_lidar");
  CHECK(cloud.header().stamp().sec() == 1000);
  CHECK(cloud.header().stamp().nanosec() == 0u);
  CHECK(cloud.point_step() == 48);
  CHECK(cloud.row_step() == 48 * 1024);
  CHECK(cloud.data().size() == 48u * 1024 * 64);
  CHECK_FALSE(cloud.is_dense());
  std::vector<std::string> names;
  for (const auto& f : cloud.fields()) names.push_back(f.name().to_string());
  CHECK(names == std::vector<std::string>{"x", "y", "z", "intensity", "t", "reflectivity", "ring",
                                          "ambient", "range"});
  int invalid = 0;
  for (uint32_t col = 0; col < 1024; ++col) {
    if (field_at<uint32_t>(cloud, 10, col, "range") != 0) continue;
    ++invalid;
    CHECK(std::isnan(field_at<float>(cloud, 10, col, "x")));
    CHECK(std::isnan(field_at<float>(cloud, 10, col, "z")));
  }
  CHECK(invalid > 100);
}

TEST_CASE("a moving sensor: each column from its own pose, so deskewing with t puts every point "
          "on the wall", "[sim_lidar]") {
  Os1Config config = noiseless();
  config.mount.translation() = Eigen::Vector3d(0.3, 0.0, 0.8);
  const Os1Model model(config);
  VehicleMotion vehicle = standing_at({0.0, 0.5, -3.0});
  vehicle.stamp_ns = kStart - 20'000'000;  // the pose is 20 ms older than the scan
  vehicle.linear_mps = Eigen::Vector3d(3.0, 0.0, 0.0);
  vehicle.angular_rps = Eigen::Vector3d(0.0, 0.0, 0.8);
  const Os1Scan scan = model.scan(tube_caster(), {}, vehicle, kStart, 0);
  const msg::PointCloud cloud = to_point_cloud(scan, config.beams.destagger_shifts(1024), "os_lidar");
  double worst_deskewed = 0.0, worst_rigid = 0.0;
  const Eigen::Isometry3d at_start = vehicle.at(kStart) * config.mount;
  for (uint32_t row = 0; row < 64; row += 3) {
    for (uint32_t col = 0; col < 1024; col += 3) {
      if (field_at<uint32_t>(cloud, row, col, "range") == 0) continue;
      const Eigen::Vector3d p(field_at<float>(cloud, row, col, "x"), field_at<float>(cloud, row, col, "y"),
                              field_at<float>(cloud, row, col, "z"));
      const int64_t t = kStart + field_at<uint32_t>(cloud, row, col, "t");
      const Eigen::Vector3d deskewed = vehicle.at(t) * config.mount * p;
      const Eigen::Vector3d rigid = at_start * p;
      worst_deskewed = std::max(worst_deskewed, std::abs(std::hypot(deskewed.y(), deskewed.z()) - kRadius));
      worst_rigid = std::max(worst_rigid, std::abs(std::hypot(rigid.y(), rigid.z()) - kRadius));
    }
  }
  CHECK(worst_deskewed < 0.003);
  CHECK(worst_rigid > 0.1);  // without the per-column poses the walls smear
  // The motion model itself: straight drive plus yaw.
  const Eigen::Isometry3d later = vehicle.at(vehicle.stamp_ns + 100'000'000);
  CHECK(Eigen::AngleAxisd(later.linear()).angle() == Approx(0.08).margin(1e-9));
  CHECK(later.translation().y() > 0.5);
}

TEST_CASE("a scan is the same for the same seed and index, different otherwise", "[sim_lidar]") {
  Os1Config config;
  config.dropout_probability = 0.01;
  const Os1Model model(config);
  config.seed = 2;
  const Os1Model other_seed(config);
  const auto vehicle = standing_at(Eigen::Vector3d::Zero());
  const auto shifts = config.beams.destagger_shifts(1024);
  const auto a = to_point_cloud(model.scan(tube_caster(), {}, vehicle, kStart, 5), shifts, "l");
  const auto b = to_point_cloud(model.scan(tube_caster(), {}, vehicle, kStart, 5), shifts, "l");
  const auto c = to_point_cloud(model.scan(tube_caster(), {}, vehicle, kStart, 6), shifts, "l");
  const auto d = to_point_cloud(other_seed.scan(tube_caster(), {}, vehicle, kStart, 5), shifts, "l");
  CHECK(a.data() == b.data());
  CHECK(a.data() != c.data());
  CHECK(a.data() != d.data());
}

TEST_CASE("configurations the OS1 does not have are refused, naming the parameter", "[sim_lidar]") {
  Os1Config config;
  config.columns = 2048;
  config.rate_hz = 20.0;
  CHECK_THAT(config.problem(), Catch::StartsWith("columns 2048 at rate_hz 20"));
  CHECK_THROWS_WITH(Os1Model(config), Catch::Contains("2048 columns run at 10 Hz only"));
  config.rate_hz = 15.0;
  CHECK_THAT(config.problem(), Catch::StartsWith("rate_hz"));
  config = Os1Config{};
  config.columns = 1000;
  CHECK_THAT(config.problem(), Catch::StartsWith("columns 1000"));
  config = Os1Config{};
  config.beams.azimuth_offsets_deg.pop_back();
  CHECK_THAT(config.problem(), Catch::Contains("64 altitudes but 63 azimuth offsets"));
  config = Os1Config{};
  config.dropout_probability = 1.5;
  CHECK_THAT(config.problem(), Catch::StartsWith("dropout.probability"));
  CHECK(Os1Config{}.problem().empty());
}

}  // namespace
}  // namespace flisp::sim::test

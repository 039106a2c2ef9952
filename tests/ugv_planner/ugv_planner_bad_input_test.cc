// Bad input from the start: a clear status and reason, never a crash, never a
// confidently wrong path.
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "components/ugv_planner/ugv_planner.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

using test::make_tunnel_scan;
using test::TunnelScan;
using test::TunnelScanSpec;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
const Eigen::Vector3d kLevel(0.0, 0.0, 9.80665);

// No path, a reason, and the timings still reported.
void check_refused(const UgvPlan& p, PlanStatus status, const std::string& reason_part) {
  INFO(to_string(p.status) << ": " << p.reason);
  CHECK(p.status == status);
  CHECK_THAT(p.reason, Catch::Contains(reason_part));
  CHECK(p.path_m.empty());
  CHECK(stage_duration_ms(p.timings, "total") >= 0.0);
}

const TunnelScan& good_scan() {
  static const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  return scan;
}

TunnelScan with_points(TunnelScan scan, const std::function<void(float*)>& edit) {
  for (std::size_t i = 0; i < scan.rows * scan.cols; ++i) edit(&scan.xyzi[4 * i]);
  return scan;
}

TEST_CASE("unusable clouds", "[planner][bad_input]") {
  const UgvPlannerParams params;
  SECTION("empty") {
    check_refused(plan(CloudView{}, kLevel, params), PlanStatus::invalid_input,
                  "cloud: the cloud is empty");
  }
  SECTION("a layout with a null pointer") {
    CloudView view;
    view.rows = 64;
    view.cols = 1024;
    check_refused(plan(view, kLevel, params), PlanStatus::invalid_input, "null x, y or z pointer");
  }
  SECTION("all NaN (no returns)") {
    const TunnelScan scan = with_points(good_scan(), [](float* p) { p[0] = p[1] = p[2] = kNan; });
    check_refused(plan(scan.view(), kLevel, params), PlanStatus::invalid_input,
                  "no point of the 65536 has finite coordinates (65536 NaN, 0 infinite)");
  }
  SECTION("all infinite") {
    const TunnelScan scan = with_points(good_scan(), [](float* p) { p[0] = p[1] = p[2] = kInf; });
    check_refused(plan(scan.view(), kLevel, params), PlanStatus::invalid_input,
                  "(0 NaN, 65536 infinite)");
  }
  SECTION("too few points") {
    TunnelScan scan = good_scan();
    for (std::size_t i = 300; i < scan.rows * scan.cols; ++i) scan.xyzi[4 * i] = kNan;
    check_refused(plan(scan.view(), kLevel, params), PlanStatus::invalid_input,
                  "the planner needs at least 500");
  }
  SECTION("kilometres") {
    const TunnelScan scan = with_points(good_scan(), [](float* p) {
      for (int k = 0; k < 3; ++k) p[k] *= 0.001f;
    });
    check_refused(plan(scan.view(), kLevel, params), PlanStatus::invalid_input,
                  "is the cloud in kilometres?");
  }
  SECTION("millimetres") {
    const TunnelScan scan = with_points(good_scan(), [](float* p) {
      for (int k = 0; k < 3; ++k) p[k] *= 1000.0f;
    });
    check_refused(plan(scan.view(), kLevel, params), PlanStatus::invalid_input,
                  "in millimetres or centimetres?");
  }
}

TEST_CASE("some infinite points: planned without them, degraded, counted", "[planner][bad_input]") {
  TunnelScan scan = good_scan();
  std::size_t made_infinite = 0;
  for (std::size_t i = 0; i < scan.rows * scan.cols; i += 97) {
    if (std::isnan(scan.xyzi[4 * i])) continue;  // no return there anyway
    scan.xyzi[4 * i + 2] = -kInf;
    ++made_infinite;
  }
  const UgvPlan p = plan(scan.view(), kLevel, UgvPlannerParams{});
  REQUIRE(p.status == PlanStatus::degraded);
  CHECK_THAT(p.reason, Catch::Contains(std::to_string(made_infinite) +
                                       " points with infinite coordinates were ignored"));
  REQUIRE(p.path_m.size() >= 2);
  CHECK(p.path_m.back().x() > 45.0);
  for (const auto& point : p.path_m) CHECK(point.y() == Approx(0.0).margin(0.02));
}

TEST_CASE("unusable accelerometer vectors", "[planner][bad_input]") {
  const CloudView view = good_scan().view();
  const UgvPlannerParams params;
  check_refused(plan(view, Eigen::Vector3d::Zero(), params), PlanStatus::invalid_input, "imu: ");
  check_refused(plan(view, Eigen::Vector3d::Zero(), params), PlanStatus::invalid_input,
                "a zero vector");
  check_refused(plan(view, {0.0, 0.0, 1.0}, params), PlanStatus::invalid_input, "is it in g?");
  check_refused(plan(view, {0.0, 0.0, 1000.0}, params), PlanStatus::invalid_input,
                "outside [4.9, 14.7]");
  check_refused(plan(view, {9.81, 0.0, 0.0}, params), PlanStatus::invalid_input,
                "rad from level (limit 0.6 rad)");
  check_refused(plan(view, {0.0, 0.0, -9.81}, params), PlanStatus::invalid_input, "rad from level");
  check_refused(plan(view, {std::nan(""), 0.0, 9.81}, params), PlanStatus::invalid_input,
                "is not finite");
}

TEST_CASE("no tunnel to plan in", "[planner][bad_input]") {
  SECTION("open space: a floor, nothing else within range") {
    TunnelScanSpec spec;
    spec.radius_m = 1000.0;
    spec.flat_floor_height_m = 990.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    check_refused(plan(scan.view(), scan.specific_force_mps2(), UgvPlannerParams{}),
                  PlanStatus::stopped, "no tunnel walls in view");
  }
  SECTION("a hall 80 m across") {
    TunnelScanSpec spec;
    spec.radius_m = 40.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    check_refused(plan(scan.view(), scan.specific_force_mps2(), UgvPlannerParams{}),
                  PlanStatus::stopped, "not a tunnel");
  }
  SECTION("walls beside the LiDAR but nothing seen ahead (10 m range)") {
    TunnelScanSpec spec;
    spec.max_range_m = 10.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    // The walls beside the vehicle give the direction; the path goes no farther
    // than the floor is seen, and says so.
    const UgvPlan p = plan(scan.view(), scan.specific_force_mps2(), UgvPlannerParams{});
    CHECK(p.status == PlanStatus::degraded);
    CHECK_THAT(p.reason, Catch::Contains("no tunnel boundaries ahead") &&
                             Catch::Contains("the path ends where the view does"));
    REQUIRE(!p.path_m.empty());
    CHECK(p.path_m.back().x() <= 10.5);
    SECTION("at 4 m range there is not even floor: stopped") {
      spec.max_range_m = 4.0;
      const TunnelScan blind = make_tunnel_scan(spec);
      check_refused(plan(blind.view(), blind.specific_force_mps2(), UgvPlannerParams{}),
                    PlanStatus::stopped, "");
    }
  }
  SECTION("seeded random points in a box") {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> uniform(-20.0f, 20.0f);
    std::vector<float> xyz(3 * 20000);
    for (float& v : xyz) v = uniform(random);
    const CloudView view =
        CloudView::interleaved(xyz.data(), 12, 12 * 20000, 0, 4, 8, 1, 20000, false);
    const UgvPlan p = plan(view, kLevel, UgvPlannerParams{});
    INFO(p.reason);
    CHECK(p.status == PlanStatus::stopped);
    CHECK(p.path_m.empty());
  }
}

TEST_CASE("invalid parameters are refused before any stage runs", "[planner][bad_input]") {
  UgvPlannerParams params;
  params.outliers.sigma_normal_m = -0.1;
  const UgvPlan p = plan(good_scan().view(), kLevel, params);
  check_refused(p, PlanStatus::invalid_input,
                "parameters: outliers.sigma_normal_m = -0.1 is outside (0, 100] m");
  CHECK(stage_duration_ms(p.timings, "attitude") < 0.0);
}

}  // namespace
}  // namespace flisp::ugv

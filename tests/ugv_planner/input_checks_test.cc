// The input checks: is this a scan in metres, and a plausible specific force?
#include "components/ugv_planner/input_checks.h"

#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

test::TunnelScan scaled(test::TunnelScan scan, float factor) {
  for (std::size_t i = 0; i < scan.xyzi.size(); i += 4) {
    for (std::size_t k = 0; k < 3; ++k) scan.xyzi[i + k] *= factor;
  }
  return scan;
}

TEST_CASE("a tunnel scan passes; its summary is sampled", "[input_checks]") {
  const test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
  const InputCheckParams params;
  const CloudSummary summary = summarize_cloud(scan.view(), params);
  CHECK_FALSE(summary.exact);
  CHECK(summary.points == 65536);
  CHECK(static_cast<double>(summary.in_range) ==
        Approx(static_cast<double>(scan.returns())).epsilon(0.02));
  CHECK(summary.median_range_m > 3.0);
  CHECK(summary.median_range_m < 30.0);
  CHECK(check_cloud(scan.view(), summary, params).empty());
}

TEST_CASE("bad clouds are named", "[input_checks]") {
  const InputCheckParams params;
  auto check = [&params](const CloudView& view) {
    return check_cloud(view, summarize_cloud(view, params), params);
  };

  SECTION("empty") { CHECK(check(CloudView{}) == "the cloud is empty (0 x 0 points)"); }
  SECTION("all NaN") {
    std::vector<float> xyz(3 * 1000, kNan);
    const auto view = CloudView::interleaved(xyz.data(), 12, 12 * 1000, 0, 4, 8, 1, 1000, false);
    CHECK(check(view) == "no point of the 1000 has finite coordinates (1000 NaN, 0 infinite)");
  }
  SECTION("all infinite") {
    std::vector<float> xyz(3 * 1000, kInf);
    const auto view = CloudView::interleaved(xyz.data(), 12, 12 * 1000, 0, 4, 8, 1, 1000, false);
    CHECK(check(view) == "no point of the 1000 has finite coordinates (0 NaN, 1000 infinite)");
  }
  SECTION("kilometres and millimetres") {
    const test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
    const test::TunnelScan km = scaled(scan, 0.001f);
    const test::TunnelScan mm = scaled(scan, 1000.0f);
    CHECK_THAT(check(km.view()), Catch::Contains("is the cloud in kilometres?"));
    CHECK_THAT(check(mm.view()), Catch::Contains("is the cloud in millimetres or centimetres?"));
  }
  SECTION("too few points, counted exactly") {
    test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
    for (std::size_t i = 400; i < scan.rows * scan.cols; ++i) scan.xyzi[4 * i] = kNan;
    const CloudSummary summary = summarize_cloud(scan.view(), params);
    CHECK(summary.exact);
    CHECK(summary.nan_points >= 65536 - 400);
    CHECK_THAT(check_cloud(scan.view(), summary, params),
               Catch::Matches("only [0-9]+ of 65536 points have a range in \\[0.3, 200\\] m; the "
                              "planner needs at least 500"));
  }
  SECTION("a null pointer") {
    CloudView view;
    view.rows = 4;
    view.cols = 4;
    CHECK_THAT(check(view), Catch::Contains("null x, y or z pointer"));
  }
}

TEST_CASE("infinite points in a good scan are counted exactly", "[input_checks]") {
  test::TunnelScan scan = test::make_tunnel_scan(test::TunnelScanSpec{});
  for (std::size_t i = 0; i < 64; ++i)
    scan.xyzi[4 * (i * 1024 + 8 * i)] = kInf;  // on the sample grid
  const CloudSummary summary = summarize_cloud(scan.view(), InputCheckParams{});
  CHECK(summary.exact);
  CHECK(summary.inf_points == 64);
  CHECK(check_cloud(scan.view(), summary, InputCheckParams{}).empty());
}

TEST_CASE("bad specific forces are named", "[input_checks]") {
  const InputCheckParams params;
  CHECK(check_specific_force({0.0, 0.0, 9.81}, params).empty());
  CHECK(check_specific_force({0.5, -0.8, 9.7}, params).empty());
  CHECK_THAT(check_specific_force({0.0, 0.0, 0.0}, params), Catch::Contains("a zero vector"));
  CHECK_THAT(check_specific_force({0.0, 0.0, 1.0}, params), Catch::Contains("is it in g?"));
  CHECK_THAT(check_specific_force({0.0, 0.0, 98.1}, params),
             Catch::Contains("magnitude 98.1 m/s^2, outside [4.9, 14.7]"));
  CHECK_THAT(check_specific_force({9.81, 0.0, 0.0}, params),
             Catch::Contains("1.5708 rad from level (limit 0.6 rad)"));
  CHECK_THAT(check_specific_force({0.0, 0.0, -9.81}, params),
             Catch::Contains("3.14159 rad from level"));
  CHECK_THAT(check_specific_force({std::nan(""), 0.0, 9.81}, params),
             Catch::Contains("is not finite"));
  CHECK_THAT(check_specific_force({0.0, 0.0, std::numeric_limits<double>::infinity()}, params),
             Catch::Contains("is not finite"));
}

}  // namespace
}  // namespace flisp::ugv

// Stage 8's smoothing of the lateral offsets (avoidance_smoothing.h).
#include "components/ugv_planner/avoidance_smoothing.h"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

TEST_CASE("blend: neighbours within 2 points get 2/3 and 1/3 of the offset", "[smoothing]") {
  const std::vector<double> o = blend_offsets(20, {{8, 10, 1.5}}, 2);
  REQUIRE(o.size() == 20);
  for (std::size_t i = 8; i <= 10; ++i) CHECK(o[i] == 1.5);
  CHECK(o[7] == Approx(1.0));
  CHECK(o[11] == Approx(1.0));
  CHECK(o[6] == Approx(0.5));
  CHECK(o[12] == Approx(0.5));
  CHECK(o[5] == 0.0);
  CHECK(o[13] == 0.0);
  SECTION("two stretches at the same distance: the mean; the nearer wins otherwise") {
    const std::vector<double> two = blend_offsets(12, {{2, 3, 1.2}, {7, 8, -1.2}}, 2);
    CHECK(two[5] == Approx(0.0));            // 2 from both: mean of 1/3 * +-1.2
    CHECK(two[4] == Approx(2.0 / 3 * 1.2));  // 1 from the first, 3 from the second
    CHECK(two[6] == Approx(-2.0 / 3 * 1.2));
  }
  SECTION("stretches at the ends and beyond the path are clipped") {
    const std::vector<double> ends = blend_offsets(5, {{0, 0, 1.0}, {4, 9, -1.0}, {7, 8, 3.0}}, 2);
    CHECK(ends[0] == 1.0);
    CHECK(ends[4] == -1.0);
    CHECK(ends[2] == Approx(0.0));  // 2 from both
  }
}

TEST_CASE("the 5-point Savitzky-Golay kernel is exact for quadratics and cubics", "[smoothing]") {
  std::vector<double> quadratic, cubic;
  for (int i = 0; i < 30; ++i) {
    const double x = 0.37 * i - 2.0;
    quadratic.push_back(0.3 * x * x - 1.1 * x + 0.7);
    cubic.push_back(0.05 * x * x * x - 0.2 * x * x + x);
  }
  const std::vector<double> q = savitzky_golay5(quadratic);
  const std::vector<double> c = savitzky_golay5(cubic);
  for (std::size_t i = 0; i < quadratic.size(); ++i) {
    CHECK(q[i] == Approx(quadratic[i]).margin(1e-12));
    CHECK(c[i] == Approx(cubic[i]).margin(1e-12));
  }
  // Not a moving average: a spike is spread with the kernel's weights.
  std::vector<double> spike(9, 0.0);
  spike[4] = 35.0;
  const std::vector<double> s = savitzky_golay5(spike);
  CHECK(s[2] == Approx(-3.0));
  CHECK(s[3] == Approx(12.0));
  CHECK(s[4] == Approx(17.0));
  CHECK(s[5] == Approx(12.0));
  CHECK(s[6] == Approx(-3.0));
  CHECK(s[0] == 0.0);  // ends copied
}

TEST_CASE("smoothing: pinned points keep their offset, the fade ends the pass", "[smoothing]") {
  const AvoidanceSmoothingParams params;
  const std::size_t n = 40, checked = 20;
  const std::vector<PinnedStretch> pins = {{6, 9, 1.5}, {17, 19, -1.0}};
  const std::vector<double> blended = blend_offsets(n, pins, 2);
  const std::vector<double> sg = savitzky_golay5(blended);
  const std::vector<double> o = smooth_avoidance_offsets(n, pins, checked, params);
  REQUIRE(o.size() == n);
  for (std::size_t i = 6; i <= 9; ++i) CHECK(o[i] == 1.5);
  for (std::size_t i = 17; i <= 19; ++i) CHECK(o[i] == -1.0);
  // Inside the checked range: the SG value.
  CHECK(o[5] == Approx(sg[5]));
  CHECK(o[11] == Approx(sg[11]));
  CHECK(o[11] != Approx(blended[11]));
  // After it, the pass fades out over 10 points: weight 1 - (k + 1) / 11.
  for (std::size_t k = 0; k < 10; ++k) {
    const double f = 1.0 - static_cast<double>(k + 1) / 11.0;
    CHECK(o[checked + k] == Approx(blended[checked + k] + f * (sg[checked + k] - blended[checked + k])));
  }
  CHECK(o[20] != Approx(blended[20]));  // the blend reaches 21; the pass changes 20
  // Beyond the transition every point is as blended (here: untouched, 0).
  for (std::size_t i = checked + 10; i < n; ++i) CHECK(o[i] == blended[i]);

  SECTION("a pin beyond the fade is blended but not smoothed") {
    const std::vector<PinnedStretch> far = {{34, 35, 2.0}};
    const std::vector<double> f = smooth_avoidance_offsets(n, far, checked, params);
    CHECK(f == blend_offsets(n, far, 2));
  }
  SECTION("no pins: all zero") {
    const std::vector<double> z = smooth_avoidance_offsets(n, {}, checked, params);
    for (const double v : z) CHECK(v == 0.0);
  }
  SECTION("the pass switched off, or a short path") {
    AvoidanceSmoothingParams off;
    off.savitzky_golay = false;
    CHECK(smooth_avoidance_offsets(n, pins, checked, off) == blended);
    CHECK(smooth_avoidance_offsets(3, {{1, 1, 1.0}}, 3, params) == blend_offsets(3, {{1, 1, 1.0}}, 2));
  }
}

TEST_CASE("smoothing parameters are validated", "[smoothing]") {
  AvoidanceSmoothingParams p;
  CHECK(p.validate().empty());
  p.blend_radius_points = 100;
  CHECK(p.validate() == "smoothing.blend_radius_points = 100 is outside [0, 50]");
  p = {};
  p.fade_points = 5000;
  CHECK(p.validate() == "smoothing.fade_points = 5000 is outside [0, 1000]");
}

}  // namespace
}  // namespace flisp::ugv

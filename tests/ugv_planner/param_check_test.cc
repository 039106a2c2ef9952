// The shared parameter checker: message shapes, open and closed low ends, NaN and
// infinities, counts, free-form requirements, and that only the first problem is kept.

#include "components/ugv_planner/param_check.h"

#include <catch2/catch.hpp>
#include <cstddef>
#include <limits>
#include <string>

using flisp::ugv::ParamCheck;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string range(double value, double lo, double hi, const char* unit = "",
                  ParamCheck::LowEnd low = ParamCheck::closed_low) {
  ParamCheck check("group");
  check.range("field", value, lo, hi, unit, low);
  return check.message();
}

}  // namespace

TEST_CASE("ParamCheck::range", "[param_check]") {
  CHECK(range(0.0, 0.0, 10.0, "m").empty());
  CHECK(range(10.0, 0.0, 10.0, "m").empty());
  CHECK(range(-1.0, 0.0, 10.0, "m") == "group.field = -1 is outside [0, 10] m");
  CHECK(range(10.5, 0.0, 10.0) == "group.field = 10.5 is outside [0, 10]");
  CHECK(range(0.0, 0.0, 1.0, "", ParamCheck::open_low) == "group.field = 0 is outside (0, 1]");
  CHECK(range(1e-9, 0.0, 1.0, "", ParamCheck::open_low).empty());
  // std::ostream's default formatting, for the value and the bounds alike.
  CHECK(range(123.456789, 0.01, 100.0, "1/m^2") ==
        "group.field = 123.457 is outside [0.01, 100] 1/m^2");
  CHECK(range(1e6, -0.5, 1e5, "rad") == "group.field = 1e+06 is outside [-0.5, 100000] rad");
}

TEST_CASE("ParamCheck::range fails NaN and infinities", "[param_check]") {
  CHECK(range(kNaN, 0.0, 1.0, "m") == "group.field = nan is outside [0, 1] m");
  CHECK(range(kInf, 0.0, kInf) == "group.field = inf is outside [0, inf]");
  CHECK(range(-kInf, -kInf, 0.0) == "group.field = -inf is outside [-inf, 0]");
}

TEST_CASE("ParamCheck::interval prints the interval given", "[param_check]") {
  ParamCheck check("step_loss");
  check.interval(true, "resume_reach_m", 6.0, "[min_reach_m = 5, 1000]", "m");
  CHECK(check.ok());
  check.interval(true, "resume_reach_m", kNaN, "[min_reach_m = 5, 1000]", "m");
  CHECK(check.message() == "step_loss.resume_reach_m = nan is outside [min_reach_m = 5, 1000] m");

  ParamCheck other("cross_section");
  other.interval(false, "path_offset_from_axis_m", 7.0, "(-radius_m, radius_m)");
  CHECK(other.message() ==
        "cross_section.path_offset_from_axis_m = 7 is outside (-radius_m, radius_m)");
}

TEST_CASE("ParamCheck::count", "[param_check]") {
  ParamCheck check("firefly");
  check.count("fireflies", 2, 2, 64);
  check.count("fireflies", 64, 2, 64);
  CHECK(check.ok());
  check.count("fireflies", 65, 2, 64);
  CHECK(check.message() == "firefly.fireflies = 65 is outside [2, 64]");

  ParamCheck big("step_loss");
  big.count("resume_frames", static_cast<std::size_t>(-1), 1, 1000000);
  CHECK(big.message() == "step_loss.resume_frames = 18446744073709551615 is outside [1, 1000000]");
}

TEST_CASE("ParamCheck keeps the first problem only", "[param_check]") {
  ParamCheck check("input");
  CHECK(check.ok());
  CHECK(check.message().empty());
  check.require(true, "never shown");
  check.range("min_point_range_m", 0.3, 0.0, 10.0, "m");
  check.set_group("attitude");
  check.require(false, "attitude.tunnel_diameter_m = 3 must be 0 (estimate) or ...");
  check.range("normal_radius_m", -1.0, 0.0, 10.0, "m", ParamCheck::open_low);
  check.count("wall_normals_used", 500, 1, 128);
  check.interval(false, "x", 1.0, "(a, b)");
  CHECK_FALSE(check.ok());
  CHECK(check.message() == "attitude.tunnel_diameter_m = 3 must be 0 (estimate) or ...");

  ParamCheck switched("input");
  switched.set_group("outliers");
  switched.range("sigma_outlier_m", 0.05, 0.1, 1000.0, "m (above outliers.sigma_normal_m)",
                 ParamCheck::open_low);
  CHECK(switched.message() ==
        "outliers.sigma_outlier_m = 0.05 is outside (0.1, 1000] m (above outliers.sigma_normal_m)");
}

TEST_CASE("ParamCheck::number formats as std::ostream does", "[param_check]") {
  CHECK(ParamCheck::number(0.0) == "0");
  CHECK(ParamCheck::number(-0.1) == "-0.1");
  CHECK(ParamCheck::number(1.0 / 3.0) == "0.333333");
  CHECK(ParamCheck::number(2e-7) == "2e-07");
  CHECK(ParamCheck::number(kNaN) == "nan");
  CHECK(ParamCheck::number(-kInf) == "-inf");
}

// load_uav_planner_params (components/uav_planner/config): YAML groups.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "components/uav_planner/config/uav_planner_config.h"
#include "core/errors.h"

namespace flisp::uav::test {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/flisp_uav_config_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

TEST_CASE("a YAML file sets the fields it names; the rest keep their defaults", "[uav_planner]") {
  const std::string path = write_file("ok",
                                      "reference:\n  desired_height_m: 6.0\n"
                                      "safety:\n  r_safe_m: 1.0\n  corridor_radius_m: 1.5\n  min_prefix_m: 8\n"
                                      "optimizer:\n  polar_samples: 12\n"
                                      "gate:\n  hold_m: 2.0\n  lintel_min_height_m: 3.7\n");
  const UavPlannerParams p = load_uav_planner_params(path);
  CHECK(p.reference.desired_height_m == 6.0);
  CHECK(p.safety.r_safe_m == 1.0);
  CHECK(p.safety.corridor_radius_m == 1.5);
  CHECK(p.safety.min_prefix_m == 8.0);
  CHECK(p.optimizer.polar_samples == 12);
  CHECK(p.gate.hold_m == 2.0);
  CHECK(p.reference.comm_radius_m == 2.5);
  std::remove(path.c_str());
}

TEST_CASE("unknown keys and invalid values are errors naming the field", "[uav_planner]") {
  const std::string unknown = write_file("unknown", "safety:\n  r_save_m: 1.0\n");
  CHECK_THROWS_WITH(load_uav_planner_params(unknown), Catch::Contains("r_save_m"));
  const std::string invalid = write_file("invalid", "safety:\n  r_safe_m: -2\n");
  CHECK_THROWS_WITH(load_uav_planner_params(invalid), Catch::Contains("safety.r_safe_m"));
  CHECK_THROWS_AS(load_uav_planner_params("/nonexistent/uav.yaml"), core::ConfigError);
  std::remove(unknown.c_str());
  std::remove(invalid.c_str());
}

}  // namespace
}  // namespace flisp::uav::test

// The planner's parameters as YAML (components/ugv_planner/config).
#include "components/ugv_planner/config/ugv_planner_config.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/errors.h"
#include "core/parameter_tree.h"
#include "core/parameters.h"

using flisp::core::ConfigError;
using flisp::core::ParameterTree;
using flisp::ugv::load_ugv_planner_params;
using flisp::ugv::UgvPlannerConfig;
using flisp::ugv::UgvPlannerParams;

namespace {

UgvPlannerParams read(const std::string& yaml) {
  const ParameterTree tree = ParameterTree::parse(yaml, "planner.yaml");
  return flisp::core::read_parameters<UgvPlannerConfig>(&tree, "planner").planner;
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an empty file gives the library's defaults", "[config]") {
  const UgvPlannerParams params = read("");
  const UgvPlannerParams defaults;
  CHECK(params.binning.horizon_m == defaults.binning.horizon_m);
  CHECK(params.obstacles.lateral_half_width_m == defaults.obstacles.lateral_half_width_m);
}

TEST_CASE("every stage's group is read", "[config]") {
  const UgvPlannerParams p = read(
      "input: {min_valid_points: 900}\n"
      "attitude: {tunnel_diameter_m: 13}\n"
      "binning: {horizon_m: 60}\n"
      "fit: {curve_degree: 3}\n"
      "outliers: {sigma_outlier_m: 0.7}\n"
      "floor_projection: {station_spacing_m: 0.25}\n"
      "obstacles: {lateral_half_width_m: 1.1}\n");
  CHECK(p.input.min_valid_points == 900u);
  CHECK(p.attitude.tunnel_diameter_m == 13.0);
  CHECK(p.binning.horizon_m == 60.0);
  CHECK(p.fit.curve_degree == 3);
  CHECK(p.outliers.sigma_outlier_m == 0.7);
  CHECK(p.floor_projection.station_spacing_m == 0.25);
  CHECK(p.obstacles.lateral_half_width_m == 1.1);
}

TEST_CASE("range problems name the field and where it was written", "[config]") {
  CHECK_THAT(error_of("fit:\n  path_horizon_m: 80\n"),
             Catch::StartsWith("planner.yaml:2:3: planner: fit.path_horizon_m = 80 is outside"));
  CHECK_THAT(error_of("obstacles:\n  lateral_half_width_m: .nan\n"),
             Catch::Contains("obstacles.lateral_half_width_m"));
  CHECK_THAT(error_of("binning:\n  horizon: 3\n"),
             Catch::Contains("unknown parameter 'binning.horizon'") &&
                 Catch::Contains("horizon_m"));
  CHECK_THAT(error_of("binning: 3\n"), Catch::Contains("parameter group 'binning'"));
}

TEST_CASE("files: read, missing, not YAML", "[config]") {
  const std::string path = "ugv_planner_config_test.yaml";
  {
    std::ofstream out(path);
    out << "attitude:\n  tunnel_diameter_m: 11.5\n";
  }
  CHECK(load_ugv_planner_params(path).attitude.tunnel_diameter_m == 11.5);
  {
    std::ofstream out(path);
    out << "attitude: [unclosed\n";
  }
  CHECK_THROWS_AS(load_ugv_planner_params(path), ConfigError);
  std::remove(path.c_str());
  CHECK_THROWS_WITH(load_ugv_planner_params(path), Catch::Contains("cannot read the parameter file"));
}

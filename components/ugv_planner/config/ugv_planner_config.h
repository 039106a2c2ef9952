// The UGV planner's parameters (UgvPlannerParams) read from YAML: one mapping per
// stage, named as the struct's groups, e.g.
//
//   attitude:
//     tunnel_diameter_m: 13.0
//   obstacles:
//     lateral_half_width_m: 0.5
//
// Every field is optional (the default applies); unknown keys, wrong types, NaN and
// out-of-range values are errors that name the file, line, field and rule
// (core/parameters.h). docs/ugv_planner.md lists the groups and fields.
#pragma once

#include <string>

#include "components/ugv_planner/ugv_planner_params.h"

namespace flisp::core {
class ParameterDeclaration;
}

namespace flisp::ugv {

/// Declares every field of `params` under "<group>.<field>" (group = input,
/// attitude, binning, fit, outliers, floor_projection, obstacles, avoidance (with
/// its subgroups firefly and smoothing), pose_correction, path_pruning, step_loss) for
/// core::read_parameters; validate() is left to the caller.
void declare_ugv_planner_params(core::ParameterDeclaration& d, UgvPlannerParams& params);

/// UgvPlannerParams as a parameter struct of its own (declare + validate), for
/// core::read_parameters and the component's parameters.
struct UgvPlannerConfig {
  UgvPlannerParams planner;
  void declare(core::ParameterDeclaration& d) { declare_ugv_planner_params(d, planner); }
  std::string validate() const { return planner.validate(); }
};

/// Reads a YAML file of planner parameters (the layout above). Throws
/// core::ConfigError naming the file, line and field of every problem, including
/// a file that cannot be read or is not YAML.
UgvPlannerParams load_ugv_planner_params(const std::string& yaml_path);

}  // namespace flisp::ugv

// The UAV planner's parameters (UavPlannerParams) read from YAML: one mapping per
// group, named as the struct's groups, e.g.
//
//   reference:
//     desired_height_m: 5.0
//   safety:
//     r_safe_m: 0.8
//
// Every field is optional (the default applies); unknown keys, wrong types, NaN and
// out-of-range values are errors that name the file, line, field and rule
// (core/parameters.h). docs/uav_planner.md lists the groups and fields.
#pragma once

#include <string>

#include "components/uav_planner/uav_planner_params.h"

namespace flisp::core {
class ParameterDeclaration;
}

namespace flisp::uav {

/// Declares every field of `params` under "<group>.<field>" (group = reference,
/// safety, optimizer, gate) for core::read_parameters; validate() is left to the caller.
void declare_uav_planner_params(core::ParameterDeclaration& d, UavPlannerParams& params);

/// UavPlannerParams as a parameter struct of its own (declare + validate).
struct UavPlannerConfig {
  UavPlannerParams planner;
  void declare(core::ParameterDeclaration& d) { declare_uav_planner_params(d, planner); }
  std::string validate() const { return planner.validate(); }
};

/// Reads a YAML file of UAV planner parameters (the layout above). Throws
/// core::ConfigError naming the file, line and field of every problem, including
/// a file that cannot be read or is not YAML.
UavPlannerParams load_uav_planner_params(const std::string& yaml_path);

}  // namespace flisp::uav

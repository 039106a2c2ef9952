#include "components/uav_planner/config/uav_planner_config.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/parameter_tree.h"
#include "core/parameters.h"

namespace flisp::uav {

// Ranges are checked by UavPlannerParams::validate() (one place for the rules);
// these declarations name and describe.
void declare_uav_planner_params(core::ParameterDeclaration& d, UavPlannerParams& params) {
  ReferenceParams& r = params.reference;
  d.field("reference.waypoint_spacing_m", r.waypoint_spacing_m,
          "the UGV path is resampled at this spacing, one UAV waypoint a sample [m]");
  d.field("reference.lowest_height_m", r.lowest_height_m,
          "eq. (25): P_lowest is the UGV path lifted by this [m]");
  d.field("reference.desired_height_m", r.desired_height_m,
          "eq. (25): P_h, the desired altitude above the floor [m]");
  d.field("reference.comm_radius_m", r.comm_radius_m,
          "eq. (25): r, the communication sphere around each P_lowest point [m]");
  SafetyParams& s = params.safety;
  d.field("safety.r_safe_m", s.r_safe_m,
          "eq. (28): no UAV segment passes closer to a cloud point [m]");
  d.field("safety.corridor_radius_m", s.corridor_radius_m,
          "eq. (30): r, the cylindrical corridor in which J1 penalises points [m]");
  d.field("safety.min_flight_height_m", s.min_flight_height_m,
          "the UAV never flies lower above the floor [m]");
  d.field("safety.min_prefix_m", s.min_prefix_m,
          "a path whose far part is unsafe is cut to its safe prefix when this long, "
          "else blocked [m]");
  OptimizerParams& o = params.optimizer;
  d.field("optimizer.alpha", o.alpha, "eq. (27): weight of J1, safety");
  d.field("optimizer.beta", o.beta, "eq. (27): weight of J2, smoothness");
  d.field("optimizer.eta", o.eta, "eq. (27): weight of J3, progress (a reward)");
  d.field("optimizer.delta", o.delta, "eq. (27): weight of J4, height consistency");
  d.field("optimizer.polar_samples", o.polar_samples, "eq. (26): angles on the polar ring");
  d.field("optimizer.initial_sample_radius_m", o.initial_sample_radius_m,
          "eq. (26): r_sp of the first sweep [m]");
  d.field("optimizer.sample_radius_shrink", o.sample_radius_shrink,
          "r_sp is multiplied by this after a sweep that moved nothing");
  d.field("optimizer.min_sample_radius_m", o.min_sample_radius_m,
          "the optimisation ends when r_sp falls below this [m]");
  d.field("optimizer.max_iterations", o.max_iterations, "sweeps over the waypoints at most");
  GateParams& g = params.gate;
  d.field("gate.lintel_min_height_m", g.lintel_min_height_m,
          "blocking points this high above the floor or higher are a lintel to dive under [m]");
  d.field("gate.dive_margin_m", g.dive_margin_m,
          "clearance under a lintel on top of r_safe [m]");
  d.field("gate.hold_m", g.hold_m,
          "the dive altitude holds this far before and after the lintel points seen [m]");
  d.field("gate.max_climb_slope", g.max_climb_slope,
          "steepest descent and climb of the dive and recovery [m/m]");
}

UavPlannerParams load_uav_planner_params(const std::string& yaml_path) {
  std::error_code error;
  if (std::filesystem::is_directory(yaml_path, error)) {
    throw core::ConfigError({yaml_path, 0, 0}, "cannot read the parameter file (it is a directory)");
  }
  std::ifstream in(yaml_path);
  if (!in) {
    throw core::ConfigError({yaml_path, 0, 0}, std::string("cannot read the parameter file (") +
                                                   std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const core::ParameterTree tree = core::ParameterTree::parse(text.str(), yaml_path);
  return core::read_parameters<UavPlannerConfig>(&tree, "UAV planner parameters").planner;
}

}  // namespace flisp::uav

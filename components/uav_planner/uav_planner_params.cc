#include "components/uav_planner/uav_planner_params.h"

#include "components/ugv_planner/param_check.h"

namespace flisp::uav {

std::string UavPlannerParams::validate() const {
  using ugv::ParamCheck;
  constexpr ParamCheck::LowEnd open = ParamCheck::open_low;
  ParamCheck c("reference");
  const ReferenceParams& r = reference;
  c.range("waypoint_spacing_m", r.waypoint_spacing_m, 0.05, 20.0, "m");
  c.range("lowest_height_m", r.lowest_height_m, 0.0, 100.0, "m", open);
  c.range("desired_height_m", r.desired_height_m, 0.0, 100.0, "m", open);
  c.range("comm_radius_m", r.comm_radius_m, 0.0, 100.0, "m", open);

  const SafetyParams& s = safety;
  c.set_group("safety");
  c.range("r_safe_m", s.r_safe_m, 0.0, 10.0, "m", open);
  c.interval(s.corridor_radius_m >= s.r_safe_m && s.corridor_radius_m <= 20.0,
             "corridor_radius_m", s.corridor_radius_m,
             "[safety.r_safe_m = " + ParamCheck::number(s.r_safe_m) + ", 20]", "m");
  c.range("min_flight_height_m", s.min_flight_height_m, 0.0, 100.0, "m");
  c.range("min_prefix_m", s.min_prefix_m, 0.0, 1000.0, "m");

  const OptimizerParams& o = optimizer;
  c.set_group("optimizer");
  c.range("alpha", o.alpha, 0.0, 1e6);
  c.range("beta", o.beta, 0.0, 1e6);
  c.range("eta", o.eta, 0.0, 1e6);
  c.range("delta", o.delta, 0.0, 1e6);
  c.count("polar_samples", o.polar_samples, 4, 360);
  c.range("initial_sample_radius_m", o.initial_sample_radius_m, 0.0, 10.0, "m", open);
  c.range("sample_radius_shrink", o.sample_radius_shrink, 0.0, 0.95, "", open);
  c.interval(o.min_sample_radius_m > 0.0 && o.min_sample_radius_m <= o.initial_sample_radius_m,
             "min_sample_radius_m", o.min_sample_radius_m,
             "(0, optimizer.initial_sample_radius_m = " +
                 ParamCheck::number(o.initial_sample_radius_m) + "]",
             "m");
  c.count("max_iterations", o.max_iterations, 1, 1000);

  const GateParams& g = gate;
  c.set_group("gate");
  c.range("lintel_min_height_m", g.lintel_min_height_m, 0.0, 100.0, "m", open);
  c.range("dive_margin_m", g.dive_margin_m, 0.0, 5.0, "m");
  c.range("hold_m", g.hold_m, 0.0, 50.0, "m");
  c.range("max_climb_slope", g.max_climb_slope, 0.0, 10.0, "", open);
  if (!c.ok()) return c.message();

  // Consistency: the heights must leave room for the UAV between its limits.
  c.require(r.desired_height_m >= s.min_flight_height_m,
            "reference.desired_height_m = " + ParamCheck::number(r.desired_height_m) +
                " is below safety.min_flight_height_m = " +
                ParamCheck::number(s.min_flight_height_m) + " m");
  const double lowest_lintel = s.min_flight_height_m + s.r_safe_m + g.dive_margin_m;
  c.require(g.lintel_min_height_m >= lowest_lintel - 1e-9,
            "gate.lintel_min_height_m = " + ParamCheck::number(g.lintel_min_height_m) +
                " m is below safety.min_flight_height_m + safety.r_safe_m + gate.dive_margin_m = " +
                ParamCheck::number(lowest_lintel) + " m: the UAV could not pass under such a lintel");
  return c.message();
}

}  // namespace flisp::uav

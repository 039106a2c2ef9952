// The baseline planners' parameters as component parameters (core/parameters.h):
// the map's under "map.", the planner's own at the top level, e.g.
//
//   params: {horizon_m: 30, map: {resolution_m: 0.1, inflation_radius_m: 0.7}}
//
// Ranges are checked by the library's validate() (one place for the rules).
#pragma once

#include "components/baseline_planners/astar_planner.h"
#include "components/baseline_planners/rrt_planner.h"

namespace flisp::core {
class ParameterDeclaration;
}

namespace flisp::baseline {

void declare_local_map_params(core::ParameterDeclaration& d, LocalMapParams& params);
void declare_astar_params(core::ParameterDeclaration& d, AstarPlannerParams& params);
void declare_rrt_params(core::ParameterDeclaration& d, RrtPlannerParams& params);

}  // namespace flisp::baseline

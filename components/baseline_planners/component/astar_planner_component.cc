// ugv/astar_planner: Method III of the paper (grid A*, components/baseline_planners)
// behind ugv/flisp_planner's ports. docs/components/baseline_planners.md.
#include "components/baseline_planners/astar_planner.h"
#include "components/baseline_planners/component/baseline_params_declaration.h"
#include "components/baseline_planners/component/baseline_planner_component.h"
#include "core/component_registry.h"

namespace flisp::baseline {

struct AstarPlanner {
  using Params = AstarPlannerParams;
  static constexpr const char* kName = "astar";
  static void declare(core::ParameterDeclaration& d, Params& params) {
    declare_astar_params(d, params);
  }
  static BaselinePlan plan(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force,
                           const Params& params) {
    return plan_astar(cloud, specific_force, params);
  }
};

}  // namespace flisp::baseline

FLISP_REGISTER_COMPONENT(
    "ugv/astar_planner", flisp::baseline::BaselinePlannerComponent<flisp::baseline::AstarPlanner>,
    "baseline UGV planner, the paper's Method III (grid A*): LiDAR cloud + IMU "
    "-> path to the goal 30 m ahead and planner status (as ugv/flisp_planner)")

// ugv/rrt_planner: Method II of the paper (OMPL's Informed RRT*,
// components/baseline_planners) behind ugv/flisp_planner's ports.
// docs/components/baseline_planners.md.
#include "components/baseline_planners/component/baseline_params_declaration.h"
#include "components/baseline_planners/component/baseline_planner_component.h"
#include "components/baseline_planners/rrt_planner.h"
#include "core/component_registry.h"

namespace flisp::baseline {

struct RrtPlanner {
  using Params = RrtPlannerParams;
  static constexpr const char* kName = "rrt";
  static void declare(core::ParameterDeclaration& d, Params& params) {
    declare_rrt_params(d, params);
  }
  static BaselinePlan plan(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force,
                           const Params& params) {
    return plan_informed_rrt_star(cloud, specific_force, params);
  }
};

}  // namespace flisp::baseline

FLISP_REGISTER_COMPONENT("ugv/rrt_planner",
                         flisp::baseline::BaselinePlannerComponent<flisp::baseline::RrtPlanner>,
                         "baseline UGV planner, the paper's Method II (OMPL Informed RRT*): LiDAR "
                         "cloud + IMU -> path to the goal 25 m ahead and planner status (as "
                         "ugv/flisp_planner)")

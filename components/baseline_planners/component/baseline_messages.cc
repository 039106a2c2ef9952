#include "components/baseline_planners/component/baseline_messages.h"

#include "components/ugv_planner/component/plan_messages.h"

namespace flisp::baseline {

msg::Path make_baseline_path(const BaselinePlan& plan, const msg::Header& header,
                             const Eigen::Vector3d& up) {
  ugv::UgvPlan as_ugv_plan;  // make_path reads the status, the reason and the points
  as_ugv_plan.status = plan.status;
  as_ugv_plan.reason = plan.reason;
  as_ugv_plan.path_m = plan.path_m;
  return ugv::make_path(as_ugv_plan, header, up);
}

msg::PlannerStatus make_baseline_status(const std::string& planner, const msg::Header& header,
                                        msg::PlannerState state, const std::string& reason,
                                        double total_s, const ugv::StageTimings& timings) {
  msg::PlannerStatus status = ugv::make_status(header, state, reason, total_s, timings);
  status.planner(planner);  // make_status names the FLISP planner
  return status;
}

}  // namespace flisp::baseline

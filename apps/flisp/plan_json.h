// The JSON document `flisp plan` writes for one planning cycle (docs/tools.md):
// {"status", "reason", "ugv_path", "uav_path", "timing_ms"} (the UGV planner's
// status, reason and timings; the UAV planner's path), then what the stages found,
// the UAV planner's own verdict under "uav", and what was read. Non-finite numbers
// are null.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/pcd_io/pcd_frame.h"
#include "components/uav_planner/uav_planner.h"
#include "components/ugv_planner/ugv_planner.h"

namespace flisp::apps {

/// What `flisp plan` was given, echoed under "input".
struct PlanInput {
  std::string cloud_file;
  const pcd::PcdFrame* frame = nullptr;
  double load_ms = 0.0;
  Eigen::Vector3d specific_force_mps2 = Eigen::Vector3d::Zero();
  std::string params_file;      ///< empty: the defaults
  std::string uav_params_file;  ///< empty: the defaults
};

/// Pretty-printed JSON (two-space indent, one path point a line), ending with a newline.
std::string plan_json(const ugv::UgvPlan& plan, const uav::UavPlan& uav_plan,
                      const PlanInput& input);

/// Length of a polyline in metres (0 for fewer than two points).
double path_length_m(const std::vector<Eigen::Vector3d>& path);

}  // namespace flisp::apps

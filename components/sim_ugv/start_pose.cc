#include "components/sim_ugv/start_pose.h"

#include <cmath>

namespace flisp::sim {

PlanPose plan_pose_of(const WorldQueries& world, const StartPose& start) {
  const Eigen::Vector3d point = world.centreline_point(start.station_m);
  const Eigen::Vector3d tangent = world.centreline_tangent(start.station_m);
  const Eigen::Vector2d left(-tangent.y(), tangent.x());
  const Eigen::Vector2d plan = point.head<2>() + start.lateral_m * left;
  return {plan.x(), plan.y(),
          std::remainder(std::atan2(tangent.y(), tangent.x()) + start.heading_rad, 2.0 * M_PI)};
}

}  // namespace flisp::sim

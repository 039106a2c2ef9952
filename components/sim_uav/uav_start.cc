#include "components/sim_uav/uav_start.h"

#include <cmath>

namespace flisp::sim {

WorldPose pose_of_start(const WorldQueries& queries, const StartPose& start) {
  const Eigen::Vector3d centre = queries.centreline_point(start.station_m);
  const Eigen::Vector3d tangent = queries.centreline_tangent(start.station_m);
  const Eigen::Vector3d left(-tangent.y(), tangent.x(), 0.0);
  WorldPose pose;
  pose.position = centre + start.lateral_m * left;
  // Off the centreline a circular section's floor is higher: measure it there.
  pose.position.z() = queries.floor_under(pose.position).height_m + start.height_m;
  pose.yaw_rad = std::atan2(tangent.y(), tangent.x()) + start.heading_rad;
  return pose;
}

}  // namespace flisp::sim

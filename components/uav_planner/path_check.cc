#include "components/uav_planner/path_check.h"

#include <sstream>

namespace flisp::uav {

PathCheck check_path(const ReferencePaths& reference, const std::vector<Eigen::Vector3d>& path,
                     const std::vector<double>& segment_clearance_m, const UavPlannerParams& params) {
  PathCheck check;
  std::ostringstream out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ReferencePoint& ref = reference.points[i];
    const double from_ugv = (path[i] - ref.lowest).norm();
    const double height = (path[i] - ref.floor).dot(reference.up);
    if (from_ugv > params.reference.comm_radius_m + 1e-6) {
      out << "waypoint " << i << " is " << from_ugv << " m from P_lowest, outside the "
          << params.reference.comm_radius_m << " m communication sphere";
    } else if (height < params.safety.min_flight_height_m - 1e-6) {
      out << "waypoint " << i << " is " << height << " m above the floor, below "
          << "safety.min_flight_height_m = " << params.safety.min_flight_height_m << " m";
    } else if (i + 1 < path.size() && segment_clearance_m[i] < params.safety.r_safe_m) {
      out << "waypoint " << i << " passes " << segment_clearance_m[i] << " m from a point (r_safe "
          << params.safety.r_safe_m << " m)";
      check.clearance = true;
    } else {
      continue;
    }
    check.safe_waypoints = i;
    check.violation = out.str();
    return check;
  }
  check.safe_waypoints = path.size();
  return check;
}

}  // namespace flisp::uav

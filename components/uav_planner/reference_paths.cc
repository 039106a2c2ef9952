#include "components/uav_planner/reference_paths.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace flisp::uav {

namespace {

Eigen::Vector3d horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  return v - v.dot(up) * up;
}

}  // namespace

std::string check_ugv_path(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up) {
  if (!up.allFinite() || up.norm() < 1e-6) {
    std::ostringstream out;
    out << "the up direction (" << up.x() << ", " << up.y() << ", " << up.z()
        << ") is not a finite non-zero vector";
    return out.str();
  }
  if (ugv_path.size() < 2) {
    return "the UGV path has " + std::to_string(ugv_path.size()) +
           " points; the UAV needs at least 2 to follow";
  }
  for (std::size_t i = 0; i < ugv_path.size(); ++i) {
    if (!ugv_path[i].allFinite()) {
      return "UGV path point " + std::to_string(i) + " is not finite";
    }
  }
  const Eigen::Vector3d unit_up = up.normalized();
  double length = 0.0;
  for (std::size_t i = 1; i < ugv_path.size(); ++i) {
    length += horizontal(ugv_path[i] - ugv_path[i - 1], unit_up).norm();
  }
  if (length < 1e-3) return "the UGV path has no horizontal extent";
  return "";
}

void build_reference_paths(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up, const ReferenceParams& params,
                           ReferencePaths& out) {
  out.up = up.normalized();
  out.points.clear();
  const double spacing = params.waypoint_spacing_m;
  auto add = [&](const Eigen::Vector3d& floor, double station, const Eigen::Vector3d& direction) {
    ReferencePoint p;
    p.floor = floor;
    p.lowest = floor + params.lowest_height_m * out.up;
    p.desired = floor + params.desired_height_m * out.up;
    p.tangent = direction;
    p.lateral = out.up.cross(direction);
    p.station_m = station;
    out.points.push_back(p);
  };
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double station = 0.0;       // of ugv_path[i - 1]
  double next_sample = 0.0;   // station of the next sample to emit
  for (std::size_t i = 1; i < ugv_path.size(); ++i) {
    const Eigen::Vector3d step = ugv_path[i] - ugv_path[i - 1];
    const double length = horizontal(step, out.up).norm();
    if (length < 1e-9) continue;  // a repeated point, or one straight above another
    direction = horizontal(step, out.up) / length;
    while (next_sample <= station + length) {
      const double t = (next_sample - station) / length;
      add(ugv_path[i - 1] + t * step, next_sample, direction);
      next_sample += spacing;
    }
    station += length;
  }
  // The last UGV point, unless the last sample already sits (nearly) on it.
  if (out.points.empty() || station - out.points.back().station_m > 0.25 * spacing) {
    add(ugv_path.back(), station, direction);
  }
}

}  // namespace flisp::uav

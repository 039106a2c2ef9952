#include "components/ugv_planner/component/detection_messages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/ugv_planner/component/plan_messages.h"

namespace flisp::ugv {

namespace {

constexpr double kMinLength_m = 0.2;

struct PathPoint {
  Eigen::Vector3d position;
  std::size_t segment;  // the point lies on points[segment] .. points[segment + 1]
};

// The point `arc_m` along the polyline from points[0]; nullopt beyond its end.
std::optional<PathPoint> point_at_arc(const std::vector<Eigen::Vector3d>& points, double arc_m) {
  if (points.size() < 2 || arc_m < 0.0) return std::nullopt;
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double length = (points[i + 1] - points[i]).norm();
    if (walked + length >= arc_m && length > 0.0) {
      const double t = (arc_m - walked) / length;
      return PathPoint{points[i] + t * (points[i + 1] - points[i]), i};
    }
    walked += length;
  }
  return std::nullopt;
}

std::string label_of(const AvoidedCluster& cluster) {
  char text[128];
  const char* side = cluster.side > 0 ? "left" : cluster.side < 0 ? "right" : "aside";
  std::snprintf(text, sizeof text, "obstacle, %zu points, passed %.1f m %s with %.2f m clearance",
                cluster.obstacle_points, std::abs(cluster.offset_m), side, cluster.clearance_m);
  return text;
}

}  // namespace

msg::Detections make_ugv_detections(const UgvPlan& plan, const msg::Header& header, const Eigen::Vector3d& up,
                                    const ObstacleDetectionParams& corridor) {
  msg::Detections out;
  out.header(header);
  out.source("ugv/flisp_planner");
  if (plan.centreline_m.size() < 2 || plan.avoided.empty()) return out;
  const std::vector<Eigen::Quaterniond> headings = level_headings(plan.centreline_m, up);
  const Eigen::Vector3d unit_up = up.normalized();
  const double height_m = corridor.max_height_above_path_m - corridor.min_height_above_path_m;
  const double centre_height_m = 0.5 * (corridor.max_height_above_path_m + corridor.min_height_above_path_m);
  for (const AvoidedCluster& cluster : plan.avoided) {
    const double middle_m = 0.5 * (cluster.obstacle_start_m + cluster.obstacle_end_m);
    const std::optional<PathPoint> at = point_at_arc(plan.centreline_m, middle_m);
    if (!at) continue;
    const Eigen::Vector3d centre = at->position + centre_height_m * unit_up;
    const Eigen::Quaterniond& q = headings[at->segment];
    msg::Detection d;
    d.kind(msg::DETECTION_OBSTACLE);
    d.label(label_of(cluster));
    d.pose().position().x(centre.x());
    d.pose().position().y(centre.y());
    d.pose().position().z(centre.z());
    d.pose().orientation().x(q.x());
    d.pose().orientation().y(q.y());
    d.pose().orientation().z(q.z());
    d.pose().orientation().w(q.w());
    d.size().x(std::max(kMinLength_m, cluster.obstacle_end_m - cluster.obstacle_start_m));
    d.size().y(2.0 * corridor.lateral_half_width_m);
    d.size().z(height_m);
    d.confidence(1.0);
    d.points(static_cast<uint32_t>(cluster.obstacle_points));
    out.detections().push_back(std::move(d));
  }
  return out;
}

}  // namespace flisp::ugv

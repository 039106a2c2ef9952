#include "components/uav_planner/component/gate_detections.h"

#include <cstdio>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flisp::uav {

msg::Detections make_gate_detections(const UavPlan& plan, const msg::Header& header) {
  constexpr double kMinSide_m = 0.1;
  msg::Detections out;
  out.header(header);
  out.source("uav/flisp_planner");
  Eigen::AlignedBox3d box;
  std::size_t points = 0;
  for (const Eigen::Vector3f& p : plan.lintel_points_m) {
    if (!p.allFinite()) continue;
    box.extend(p.cast<double>());
    ++points;
  }
  if (points == 0) return out;
  const Eigen::Vector3d centre = box.center();
  const Eigen::Vector3d size = box.sizes().cwiseMax(kMinSide_m);
  char label[96];
  std::snprintf(label, sizeof label, "gate lintel, %zu points, lowest %.2f m above the floor", points,
                plan.gate.lowest_lintel_height_m);
  msg::Detection d;
  d.kind(msg::DETECTION_GATE);
  d.label(label);
  d.pose().position().x(centre.x());
  d.pose().position().y(centre.y());
  d.pose().position().z(centre.z());
  d.pose().orientation().w(1.0);
  d.size().x(size.x());
  d.size().y(size.y());
  d.size().z(size.z());
  d.confidence(1.0);
  d.points(static_cast<uint32_t>(points));
  out.detections().push_back(std::move(d));
  return out;
}

}  // namespace flisp::uav

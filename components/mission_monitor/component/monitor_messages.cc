#include "components/mission_monitor/component/monitor_messages.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/clock.h"

namespace flisp::mission {

double seconds_of(const msg::Header& header) {
  return core::ns_to_seconds(core::from_msg_time(header.stamp()));
}

CycleState cycle_state_of(msg::PlannerState state) {
  switch (state) {
    case msg::PLANNER_OK:
      return CycleState::kOk;
    case msg::PLANNER_DEGRADED:
      return CycleState::kDegraded;
    case msg::PLANNER_STALE_INPUT:
      return CycleState::kStaleInput;
    case msg::PLANNER_FAILED:
      return CycleState::kFailed;
    case msg::PLANNER_STOPPED:
      return CycleState::kStopped;
    case msg::PLANNER_INVALID_INPUT:
      return CycleState::kInvalidInput;
  }
  return CycleState::kFailed;  // an enumerator this build does not know
}

Eigen::Vector3d position_of(const msg::Odometry& odometry) {
  const msg::Vector3& p = odometry.pose().position();
  return {p.x(), p.y(), p.z()};
}

double speed_of(const msg::Odometry& odometry) {
  const msg::Vector3& v = odometry.twist().linear();
  return Eigen::Vector3d(v.x(), v.y(), v.z()).norm();
}

double tilt_of(const msg::Odometry& odometry) {
  const msg::Quaternion& q = odometry.pose().orientation();
  const Eigen::Quaterniond body(q.w(), q.x(), q.y(), q.z());
  const double up_z = (body.normalized() * Eigen::Vector3d::UnitZ()).z();
  return std::acos(std::clamp(up_z, -1.0, 1.0));
}

std::vector<Eigen::Vector3d> points_of(const msg::Path& path) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(path.poses().size());
  for (const msg::PoseStamped& pose : path.poses()) {
    const msg::Vector3& p = pose.pose().position();
    points.emplace_back(p.x(), p.y(), p.z());
  }
  return points;
}

}  // namespace flisp::mission

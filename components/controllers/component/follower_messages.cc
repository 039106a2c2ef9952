#include "components/controllers/component/follower_messages.h"

#include <algorithm>
#include <cmath>

#include "components/controllers/hold_decision.h"

namespace flisp::control {

Eigen::Isometry3d Mount::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  t.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d isometry_of(const msg::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  Eigen::Quaterniond rotation(q.w(), q.x(), q.y(), q.z());
  if (rotation.norm() < 1e-9) rotation = Eigen::Quaterniond::Identity();
  t.linear() = rotation.normalized().toRotationMatrix();
  return t;
}

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

std::string path_problem(const msg::Path& path) {
  switch (path.status()) {
    case msg::PATH_BLOCKED:
      return "BLOCKED" + (path.reason().empty() ? std::string() : ": " + path.reason());
    case msg::PATH_INVALID:
      return "INVALID" + (path.reason().empty() ? std::string() : ": " + path.reason());
    default:
      return path.poses().empty() ? "empty path" : "";
  }
}

std::vector<Eigen::Vector3d> positions_in(const msg::Path& path, const Eigen::Isometry3d& odom_from_path) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(path.poses().size());
  for (const msg::PoseStamped& pose : path.poses()) {
    const auto& p = pose.pose().position();
    points.push_back(odom_from_path * Eigen::Vector3d(p.x(), p.y(), p.z()));
  }
  return points;
}

msg::Path trajectory_path(const trajectory::Trajectory& trajectory, double step_s,
                          const std::string& frame_id, core::TimeNs stamp) {
  msg::Path path;
  path.header().frame_id(frame_id);
  path.header().stamp(core::to_msg_time(stamp));
  path.status(msg::PATH_VALID);
  const int steps = std::max(1, static_cast<int>(std::ceil(trajectory.duration_s() / step_s)));
  for (int i = 0; i <= steps; ++i) {
    const double t = std::min(i * step_s, trajectory.duration_s());
    const trajectory::TrajectoryState s = trajectory.sample(t);
    msg::PoseStamped pose;
    pose.header().frame_id(frame_id);
    pose.header().stamp(core::to_msg_time(stamp + core::seconds_to_ns(t)));
    pose.pose().position().x(s.position.x());
    pose.pose().position().y(s.position.y());
    pose.pose().position().z(s.position.z());
    pose.pose().orientation().z(std::sin(0.5 * s.yaw_rad));
    pose.pose().orientation().w(std::cos(0.5 * s.yaw_rad));
    path.poses().push_back(pose);
  }
  return path;
}

void log_hold_change(core::Logger& log, const std::string& previous, const std::string& reason) {
  if (!reason.empty()) {
    if (hold_kind(reason) != hold_kind(previous)) log.warn("holding: " + reason);
  } else if (!previous.empty()) {
    log.info("tracking again");
  }
}

}  // namespace flisp::control

#include "components/ugv_planner/component/plan_messages.h"

#include <cmath>

namespace flisp::ugv {

msg::PlannerState planner_state_of(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok:
      return msg::PLANNER_OK;
    case PlanStatus::degraded:
      return msg::PLANNER_DEGRADED;
    case PlanStatus::stopped:
      return msg::PLANNER_STOPPED;
    case PlanStatus::invalid_input:
      return msg::PLANNER_INVALID_INPUT;
  }
  return msg::PLANNER_FAILED;
}

msg::PathStatus path_status_of(PlanStatus status) {
  return path_status_of(planner_state_of(status));
}

msg::PathStatus path_status_of(msg::PlannerState state) {
  switch (state) {
    case msg::PLANNER_OK:
    case msg::PLANNER_DEGRADED:
      return msg::PATH_VALID;
    case msg::PLANNER_STOPPED:
      return msg::PATH_BLOCKED;
    case msg::PLANNER_STALE_INPUT:
    case msg::PLANNER_FAILED:
    case msg::PLANNER_INVALID_INPUT:
      return msg::PATH_INVALID;
  }
  return msg::PATH_INVALID;
}

const char* to_string(msg::PlannerState state) {
  switch (state) {
    case msg::PLANNER_OK:
      return "ok";
    case msg::PLANNER_DEGRADED:
      return "degraded";
    case msg::PLANNER_STALE_INPUT:
      return "stale input";
    case msg::PLANNER_FAILED:
      return "failed";
    case msg::PLANNER_STOPPED:
      return "stopped";
    case msg::PLANNER_INVALID_INPUT:
      return "invalid input";
  }
  return "unknown";
}

std::vector<Eigen::Quaterniond> level_headings(const std::vector<Eigen::Vector3d>& points,
                                               const Eigen::Vector3d& up_in) {
  const Eigen::Vector3d up =
      up_in.allFinite() && up_in.norm() > 1e-9 ? up_in.normalized() : Eigen::Vector3d::UnitZ();
  auto level = [&up](const Eigen::Vector3d& direction) -> Eigen::Vector3d {
    return direction - up * up.dot(direction);
  };
  // The frame's own x, levelled; if x is (nearly) up, its y.
  Eigen::Vector3d heading = level(Eigen::Vector3d::UnitX());
  if (heading.norm() < 1e-6) heading = level(Eigen::Vector3d::UnitY());
  heading.normalize();

  std::vector<Eigen::Quaterniond> headings;
  headings.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    if (i + 1 < points.size()) {
      direction = points[i + 1] - points[i];
    } else if (i > 0) {
      direction = points[i] - points[i - 1];
    }
    const Eigen::Vector3d levelled = level(direction);
    if (levelled.allFinite() && levelled.norm() > 1e-9) heading = levelled.normalized();
    Eigen::Matrix3d rotation;
    rotation.col(0) = heading;
    rotation.col(1) = up.cross(heading);
    rotation.col(2) = up;
    headings.emplace_back(rotation);
    headings.back().normalize();
  }
  return headings;
}

msg::Path make_empty_path(const msg::Header& header, msg::PathStatus status,
                          const std::string& reason) {
  msg::Path path;
  path.header(header);
  path.status(status);
  path.reason(reason);
  return path;
}

namespace {

// `points` as poses with level headings about `up`, each with the path's header.
msg::Path path_of(const std::vector<Eigen::Vector3d>& points, msg::PathStatus status,
                  const std::string& reason, const msg::Header& header, const Eigen::Vector3d& up) {
  msg::Path path = make_empty_path(header, status, reason);
  const std::vector<Eigen::Quaterniond> headings = level_headings(points, up);
  msg::Header pose_header = header;
  pose_header.seq(0);
  path.poses().resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    msg::PoseStamped& pose = path.poses()[i];
    pose.header(pose_header);
    pose.pose().position().x(points[i].x());
    pose.pose().position().y(points[i].y());
    pose.pose().position().z(points[i].z());
    pose.pose().orientation().x(headings[i].x());
    pose.pose().orientation().y(headings[i].y());
    pose.pose().orientation().z(headings[i].z());
    pose.pose().orientation().w(headings[i].w());
  }
  return path;
}

std::string reason_of(const UgvPlan& plan) {
  return plan.status == PlanStatus::ok ? std::string() : plan.reason;
}

}  // namespace

msg::Path make_path(const UgvPlan& plan, const msg::Header& header, const Eigen::Vector3d& up) {
  return path_of(plan.path_m, path_status_of(plan.status), reason_of(plan), header, up);
}

msg::Path make_centreline(const UgvPlan& plan, const msg::Header& header,
                          const Eigen::Vector3d& up) {
  return path_of(plan.centreline_m, path_status_of(plan.status), reason_of(plan), header, up);
}

msg::PlannerStatus make_status(const msg::Header& header, msg::PlannerState state,
                               const std::string& reason, double total_s,
                               const StageTimings& timings) {
  msg::PlannerStatus status;
  status.header(header);
  status.planner("flisp");
  status.state(state);
  status.reason(reason);
  status.total_duration(total_s);
  status.stages().reserve(timings.size());
  for (const StageTiming& timing : timings) {
    if (timing.stage == "total") continue;
    msg::StageTiming stage;
    stage.stage(timing.stage);
    stage.duration(timing.duration_ms * 1e-3);
    status.stages().push_back(std::move(stage));
  }
  return status;
}

}  // namespace flisp::ugv

#include "components/uav_planner/component/uav_messages.h"

#include <cmath>
#include <cstdint>
#include <exception>

#include <Eigen/Geometry>

#include "components/point_cloud_utils/point_cloud_fields.h"

namespace flisp::uav {

namespace {

bool host_is_big_endian() {
  const std::uint16_t probe = 1;
  return *reinterpret_cast<const std::uint8_t*>(&probe) == 0;
}

}  // namespace

msg::PlannerState planner_state_of(UavPlanStatus status) {
  switch (status) {
    case UavPlanStatus::ok: return msg::PLANNER_OK;
    case UavPlanStatus::shortened: return msg::PLANNER_DEGRADED;
    case UavPlanStatus::blocked: return msg::PLANNER_STOPPED;
    case UavPlanStatus::invalid_input: return msg::PLANNER_INVALID_INPUT;
  }
  return msg::PLANNER_FAILED;
}

msg::PathStatus path_status_of(UavPlanStatus status) {
  switch (status) {
    case UavPlanStatus::ok: return msg::PATH_VALID;
    case UavPlanStatus::shortened: return msg::PATH_PARTIAL;
    case UavPlanStatus::blocked: return msg::PATH_BLOCKED;
    case UavPlanStatus::invalid_input: return msg::PATH_INVALID;
  }
  return msg::PATH_INVALID;
}

std::vector<Eigen::Vector3d> positions_of(const msg::Path& path) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(path.poses().size());
  for (const msg::PoseStamped& pose : path.poses()) {
    const auto& p = pose.pose().position();
    points.emplace_back(p.x(), p.y(), p.z());
  }
  return points;
}

Eigen::Vector3d up_of(const msg::Path& path) {
  if (path.poses().empty()) return Eigen::Vector3d::UnitZ();
  const auto& o = path.poses().front().pose().orientation();
  const Eigen::Quaterniond q(o.w(), o.x(), o.y(), o.z());
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) return Eigen::Vector3d::UnitZ();
  return q.normalized() * Eigen::Vector3d::UnitZ();
}

std::string view_of(const msg::PointCloud& cloud, ugv::CloudView& view) {
  view = ugv::CloudView{};
  if (const std::string bad = cloud::check_geometry(cloud); !bad.empty()) return bad;
  cloud::XyzLayout layout;
  try {
    layout = cloud::XyzLayout::of(cloud);
  } catch (const std::exception& error) {
    return error.what();
  }
  if (layout.is_double || cloud.is_bigendian() != host_is_big_endian()) {
    return "x, y, z must be float32 in the machine's byte order";
  }
  view = ugv::CloudView::interleaved(cloud.data().data(), layout.point_step, cloud.row_step(),
                                     layout.offsets[0], layout.offsets[1], layout.offsets[2],
                                     cloud.height(), cloud.width(), cloud.height() > 1);
  return view.check();
}

msg::Path make_holding_path(const msg::Header& header, msg::PathStatus status,
                            const std::string& reason) {
  msg::Path path;
  path.header(header);
  path.status(status);
  path.reason(reason);
  return path;
}

msg::Path make_uav_path(const UavPlan& plan, const msg::Header& header, const Eigen::Vector3d& up_in) {
  msg::Path path = make_holding_path(header, path_status_of(plan.status),
                                     plan.status == UavPlanStatus::ok ? std::string() : plan.reason);
  const Eigen::Vector3d up = up_in.normalized();
  msg::Header pose_header = header;
  pose_header.seq(0);
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();
  path.poses().resize(plan.path_m.size());
  for (std::size_t i = 0; i < plan.path_m.size(); ++i) {
    const std::size_t n = plan.path_m.size();
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    if (i + 1 < n) direction = plan.path_m[i + 1] - plan.path_m[i];
    else if (i > 0) direction = plan.path_m[i] - plan.path_m[i - 1];
    direction -= direction.dot(up) * up;
    if (direction.norm() > 1e-9) heading = direction.normalized();
    Eigen::Matrix3d rotation;
    rotation.col(0) = heading;
    rotation.col(1) = up.cross(heading);
    rotation.col(2) = up;
    const Eigen::Quaterniond q(rotation);
    msg::PoseStamped& pose = path.poses()[i];
    pose.header(pose_header);
    pose.pose().position().x(plan.path_m[i].x());
    pose.pose().position().y(plan.path_m[i].y());
    pose.pose().position().z(plan.path_m[i].z());
    pose.pose().orientation().x(q.x());
    pose.pose().orientation().y(q.y());
    pose.pose().orientation().z(q.z());
    pose.pose().orientation().w(q.w());
  }
  return path;
}

msg::PlannerStatus make_uav_status(const msg::Header& header, msg::PlannerState state,
                                   const std::string& reason, double total_s,
                                   const ugv::StageTimings& timings) {
  msg::PlannerStatus status;
  status.header(header);
  status.planner("flisp_uav");
  status.state(state);
  status.reason(reason);
  status.total_duration(total_s);
  for (const ugv::StageTiming& timing : timings) {
    if (timing.stage == "total") continue;
    msg::StageTiming stage;
    stage.stage(timing.stage);
    stage.duration(timing.duration_ms * 1e-3);
    status.stages().push_back(std::move(stage));
  }
  return status;
}

}  // namespace flisp::uav

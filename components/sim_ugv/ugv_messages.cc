#include "components/sim_ugv/ugv_messages.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace flisp::sim {
namespace {

msg::Vector3 vector(const Eigen::Vector3d& v) {
  msg::Vector3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

msg::Quaternion quaternion(const Eigen::Quaterniond& q) {
  msg::Quaternion out;
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
  out.w(q.w());
  return out;
}

msg::Header header(core::TimeNs stamp, const std::string& frame) {
  msg::Header out;
  out.stamp(core::to_msg_time(stamp));
  out.frame_id(frame);
  return out;
}

std::array<double, 9> diagonal3(double variance) {
  return {variance, 0.0, 0.0, 0.0, variance, 0.0, 0.0, 0.0, variance};
}

}  // namespace

UgvCommand to_command(const msg::VelocitySetpoint& setpoint) {
  UgvCommand command;
  command.forward_mps = setpoint.linear().x();
  command.yaw_rate_rps = setpoint.angular().z();
  command.hold = setpoint.hold();
  command.stamp_s = core::ns_to_seconds(core::from_msg_time(setpoint.header().stamp()));
  return command;
}

msg::Odometry ground_truth_message(const UgvModel& model, core::TimeNs stamp,
                                   const Frames& frames) {
  const UgvState& s = model.state();
  msg::Odometry odom;
  odom.header(header(stamp, frames.world));
  odom.child_frame_id(frames.base);
  odom.pose().position(vector(s.position));
  odom.pose().orientation(quaternion(Eigen::Quaterniond(s.rotation)));
  odom.twist().linear(vector(s.rotation.transpose() * model.motion().velocity()));
  odom.twist().angular(vector(model.motion().angular_velocity()));
  // Ground truth: exact, so all covariances stay zero.
  return odom;
}

msg::Odometry odometry_message(const WheelOdometry& odometry, core::TimeNs stamp,
                               const Frames& frames) {
  msg::Odometry odom;
  odom.header(header(stamp, frames.odom));
  odom.child_frame_id(frames.base);
  odom.pose().position(vector({odometry.x_m(), odometry.y_m(), 0.0}));
  odom.pose().orientation(quaternion(
      Eigen::Quaterniond(Eigen::AngleAxisd(odometry.yaw_rad(), Eigen::Vector3d::UnitZ()))));
  odom.pose_covariance(odometry.pose_covariance());
  odom.twist().linear(vector({odometry.speed_mps(), 0.0, 0.0}));
  odom.twist().angular(vector({0.0, 0.0, odometry.yaw_rate_rps()}));
  odom.twist_covariance(odometry.twist_covariance());
  return odom;
}

msg::Imu imu_message(const ImuSample& sample, const ImuErrors& errors, core::TimeNs stamp,
                     const std::string& frame) {
  msg::Imu imu;
  imu.header(header(stamp, frame));
  imu.orientation().w(1.0);
  imu.orientation_covariance()[0] = -1.0;  // no orientation estimate
  imu.angular_velocity(vector(sample.angular_rate));
  imu.angular_velocity_covariance(diagonal3(errors.gyro_noise_rps * errors.gyro_noise_rps));
  imu.linear_acceleration(vector(sample.specific_force));
  imu.linear_acceleration_covariance(diagonal3(errors.accel_noise_mps2 * errors.accel_noise_mps2));
  return imu;
}

msg::TunnelProgress progress_message(const TunnelCoordinates& where, double yaw_rad,
                                     double length_m, core::TimeNs stamp, const Frames& frames) {
  msg::TunnelProgress progress;
  progress.header(header(stamp, frames.world));
  progress.station(where.station_m);
  progress.lateral(where.lateral_m);
  progress.heading_error(std::remainder(yaw_rad - where.heading_rad, 2.0 * M_PI));
  progress.length(length_m);
  return progress;
}

msg::Path centreline_message(const std::vector<CentrelinePoint>& points, double requested_m,
                             core::TimeNs stamp, const Frames& frames) {
  msg::Path path;
  path.header(header(stamp, frames.world));
  std::vector<msg::PoseStamped> poses;
  poses.reserve(points.size());
  for (const CentrelinePoint& point : points) {
    msg::PoseStamped pose;
    pose.header(header(stamp, frames.world));
    pose.pose().position(vector(point.position));
    pose.pose().orientation(quaternion(
        Eigen::Quaterniond(Eigen::AngleAxisd(point.yaw_rad, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(point.pitch_rad, Eigen::Vector3d::UnitY()))));
    poses.push_back(std::move(pose));
  }
  const double covered =
      points.empty() ? 0.0 : std::abs(points.back().station_m - points.front().station_m);
  path.poses(std::move(poses));
  if (covered + 1e-6 < requested_m) {
    path.status(msg::PATH_PARTIAL);
    std::ostringstream reason;
    reason << std::fixed << std::setprecision(1) << "the tunnel ends " << covered << " m ahead";
    path.reason(reason.str());
  } else {
    path.status(msg::PATH_VALID);
  }
  return path;
}

msg::Collision collision_message(const UgvCollision& collision, core::TimeNs stamp,
                                 const Frames& frames) {
  msg::Collision out;
  out.header(header(stamp, frames.world));
  out.body("ugv");
  out.obstacle(collision.what);
  out.point(vector(collision.point));
  out.penetration(collision.penetration_m);
  return out;
}

}  // namespace flisp::sim

#include "components/mavlink_bridge/safety_gate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace flisp::mavlink_bridge {

const char* cause_name(HoldCause cause) {
  switch (cause) {
    case HoldCause::kNone: return "NONE";
    case HoldCause::kOperator: return "OPERATOR";
    case HoldCause::kFollower: return "FOLLOWER";
    case HoldCause::kSetpointStale: return "SETPOINT";
    case HoldCause::kTrack: return "TRACK";
    case HoldCause::kUavPose: return "UAV_POSE";
    case HoldCause::kUgvOdometry: return "UGV_ODOMETRY";
    case HoldCause::kPath: return "PATH";
    case HoldCause::kCloud: return "CLOUD";
    case HoldCause::kSphere: return "SPHERE";
    case HoldCause::kBounds: return "BOUNDS";
    case HoldCause::kWall: return "WALL";
    case HoldCause::kVehicle: return "VEHICLE";
  }
  return "?";
}

namespace {

const char* track_state_name(TrackState state) {
  switch (state) {
    case TrackState::kSearching: return "SEARCHING";
    case TrackState::kTracking: return "TRACKING";
    case TrackState::kCoasting: return "COASTING";
    case TrackState::kLost: return "LOST";
  }
  return "?";
}

template <class... Parts>
std::string text(const Parts&... parts) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed;
  (out << ... << parts);
  return out.str();
}

SafetyDecision hold(HoldCause cause, std::string reason) { return SafetyDecision{true, cause, std::move(reason)}; }

// How far `p` is outside the box (0 inside).
double outside_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d below = (lo - p).cwiseMax(0.0);
  const Eigen::Vector3d above = (p - hi).cwiseMax(0.0);
  return (below + above).norm();
}

double segment_distance_sq(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& q) {
  const Eigen::Vector3d ab = b - a;
  const double len_sq = ab.squaredNorm();
  const double t = len_sq > 0.0 ? std::clamp((q - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).squaredNorm();
}

// The yaw of `q` about base_link's z: setpoints are in the UAV's level (yaw
// only) body frame, as the follower gives them.
Eigen::Matrix3d yaw_only(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d forward = q.normalized() * Eigen::Vector3d::UnitX();
  return Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

Eigen::Vector3d SafetyGate::predicted_position(const PoseInput& pose, const UgvMotionInput& ugv,
                                               const Eigen::Vector3d& body_velocity) const {
  const Eigen::Vector3d relative_velocity =
      yaw_only(pose.orientation) * body_velocity - ugv.linear - ugv.angular.cross(pose.position);
  return pose.position + relative_velocity * params_.horizon_s;
}

std::optional<SafetyDecision> SafetyGate::check_inputs(const SafetyInputs& in, double now_s) const {
  const SafetyParams& p = params_;
  if (in.operator_hold) return hold(HoldCause::kOperator, "operator hold: " + *in.operator_hold);
  if (!in.setpoint) return hold(HoldCause::kSetpointStale, "no setpoint received");
  if (now_s - in.setpoint->stamp_s > p.setpoint_timeout_s) {
    return hold(HoldCause::kSetpointStale, text("setpoint stale (", now_s - in.setpoint->stamp_s, " s old, timeout ",
                                                p.setpoint_timeout_s, " s)"));
  }
  if (in.setpoint->hold) return hold(HoldCause::kFollower, "follower holds: " + in.setpoint->reason);
  if (p.use_track) {
    if (!in.track) return hold(HoldCause::kTrack, "no track received");
    const TrackInput& track = *in.track;
    if (now_s - track.stamp_s > p.track_timeout_s) {
      return hold(HoldCause::kTrack, text("track stale (", now_s - track.stamp_s, " s old, timeout ", p.track_timeout_s, " s)"));
    }
    if (track.state != TrackState::kTracking) {
      return hold(HoldCause::kTrack, text("track ", track_state_name(track.state), " (", track.time_since_measurement_s,
                                          " s since the last measurement)"));
    }
    if (track.time_since_measurement_s > p.max_time_since_measurement_s) {
      return hold(HoldCause::kTrack, text("track: ", track.time_since_measurement_s, " s since the last measurement (max ",
                                          p.max_time_since_measurement_s, " s)"));
    }
  }
  if (!in.uav_pose) return hold(HoldCause::kUavPose, "no UAV pose received");
  if (now_s - in.uav_pose->stamp_s > p.pose_timeout_s) {
    return hold(HoldCause::kUavPose, text("UAV pose stale (", now_s - in.uav_pose->stamp_s, " s old, timeout ",
                                          p.pose_timeout_s, " s)"));
  }
  if (!in.ugv) return hold(HoldCause::kUgvOdometry, "no UGV odometry received");
  if (now_s - in.ugv->stamp_s > p.ugv_odometry_timeout_s) {
    return hold(HoldCause::kUgvOdometry, text("UGV odometry stale (", now_s - in.ugv->stamp_s, " s old, timeout ",
                                              p.ugv_odometry_timeout_s, " s)"));
  }
  if (!in.path) return hold(HoldCause::kPath, "no UAV path received");
  if (now_s - in.path->stamp_s > p.path_timeout_s) {
    return hold(HoldCause::kPath, text("UAV path stale (", now_s - in.path->stamp_s, " s old, timeout ", p.path_timeout_s, " s)"));
  }
  if (in.path->state == PathState::kBlocked || in.path->state == PathState::kInvalid) {
    return hold(HoldCause::kPath, std::string("UAV path ") + (in.path->state == PathState::kBlocked ? "BLOCKED" : "INVALID") +
                                      (in.path->reason.empty() ? "" : ": " + in.path->reason));
  }
  if (p.use_cloud) {
    if (!in.cloud) return hold(HoldCause::kCloud, "no cloud received");
    if (now_s - in.cloud->stamp_s > p.cloud_timeout_s) {
      return hold(HoldCause::kCloud, text("cloud stale (", now_s - in.cloud->stamp_s, " s old, timeout ", p.cloud_timeout_s, " s)"));
    }
  }
  return std::nullopt;
}

std::optional<SafetyDecision> SafetyGate::check_geometry(const SafetyInputs& in, double now_s) const {
  const SafetyParams& p = params_;
  const Eigen::Vector3d now_position = in.uav_pose->position;
  const Eigen::Vector3d ahead = predicted_position(*in.uav_pose, *in.ugv, in.setpoint->velocity);

  const double d_now = (now_position - p.sphere_centre).norm();
  const double d_ahead = (ahead - p.sphere_centre).norm();
  if (d_ahead > p.sphere_radius_m && d_ahead > d_now) {
    return hold(HoldCause::kSphere, text("setpoint would leave the communication sphere: ", d_ahead, " m from its centre in ",
                                         p.horizon_s, " s (radius ", p.sphere_radius_m, " m, now ", d_now, " m)"));
  }
  const double out_now = outside_box(now_position, p.bounds_min, p.bounds_max);
  const double out_ahead = outside_box(ahead, p.bounds_min, p.bounds_max);
  if (out_ahead > 0.0 && out_ahead > out_now) {
    return hold(HoldCause::kBounds, text("setpoint would leave the bounds by ", out_ahead, " m in ", p.horizon_s,
                                         " s at (", ahead.x(), ", ", ahead.y(), ", ", ahead.z(), ")"));
  }
  if (p.use_cloud && !in.cloud->points.empty()) {
    // The cloud was taken from where the UGV was at its stamp: the UAV's
    // positions are moved back there (UGV translation only; 0.1 s at 1 m/s is 0.1 m).
    const Eigen::Vector3d shift = in.ugv->linear * std::max(0.0, now_s - in.cloud->stamp_s);
    const Eigen::Vector3d a = now_position + shift, b = ahead + shift;
    double segment_sq = std::numeric_limits<double>::infinity(), start_sq = segment_sq, end_sq = segment_sq;
    for (const Eigen::Vector3f& point : in.cloud->points) {
      const Eigen::Vector3d q = point.cast<double>();
      segment_sq = std::min(segment_sq, segment_distance_sq(a, b, q));
      start_sq = std::min(start_sq, (a - q).squaredNorm());
      end_sq = std::min(end_sq, (b - q).squaredNorm());
    }
    // Moving away from the nearest point is let through: the way out of a tight spot.
    if (segment_sq < p.clearance_m * p.clearance_m && end_sq <= start_sq) {
      return hold(HoldCause::kWall, text("setpoint would pass ", std::sqrt(segment_sq), " m from the tunnel (clearance ",
                                         p.clearance_m, " m, now ", std::sqrt(start_sq), " m)"));
    }
  }
  return std::nullopt;
}

SafetyDecision SafetyGate::evaluate(const SafetyInputs& inputs, double now_s) const {
  if (auto refused = check_inputs(inputs, now_s)) return *refused;
  if (auto refused = check_geometry(inputs, now_s)) return *refused;
  return SafetyDecision{false, HoldCause::kNone, ""};
}

}  // namespace flisp::mavlink_bridge

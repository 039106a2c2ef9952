// The bridge's last word before a setpoint goes to the vehicle: hold (zero
// velocity) with a reason, or pass. Everything is in the UGV's base_link (the
// tracker's frame), times are the caller's clock in seconds.
//
// Checks, in this order (the first that fails names the hold):
//  1. operator hold; the follower's own hold (its reason is passed on);
//  2. inputs fresh: the follower's setpoint, the track (when used: state
//     TRACKING, time_since_measurement bounded), the UAV pose, the UGV odometry, the UAV
//     path (and not BLOCKED or INVALID), the cloud (when used);
//  3. the setpoint's predicted motion over horizon_s, relative to the UGV
//     (docs/components/mavlink_bridge.md, "Geometry"):
//       p(h) = p + (R·v_cmd − v_ugv − ω_ugv × p)·h
//     refused when p(h) is outside the communication sphere (eq. 25) or the
//     bounds box and farther outside than p now, or when the segment p → p(h)
//     passes closer than clearance_m to a cloud point while not moving away
//     from the nearest point. Motions that bring the UAV back are let through.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace flisp::mavlink_bridge {

enum class HoldCause {
  kNone,
  kOperator,
  kFollower,
  kSetpointStale,
  kTrack,
  kUavPose,
  kUgvOdometry,
  kPath,
  kCloud,
  kSphere,
  kBounds,
  kWall,
  kVehicle,  ///< not in OFFBOARD, not armed, or the link lost (set by the bridge, not the gate)
};
const char* cause_name(HoldCause cause);

struct SafetyParams {
  double setpoint_timeout_s = 0.25;
  bool use_track = true;  ///< false: no tracker state to check (uav_pose's staleness still is)
  double track_timeout_s = 0.3;
  double max_time_since_measurement_s = 0.3;
  double pose_timeout_s = 0.3;
  double ugv_odometry_timeout_s = 0.3;
  double path_timeout_s = 1.0;
  bool use_cloud = true;
  double cloud_timeout_s = 0.5;
  double horizon_s = 0.5;
  Eigen::Vector3d sphere_centre{0.0, 0.0, 3.5};  ///< eq. 25: 3.5 m above the UGV
  double sphere_radius_m = 2.5;
  Eigen::Vector3d bounds_min{-10.0, -6.0, 0.5};
  Eigen::Vector3d bounds_max{10.0, 6.0, 8.0};
  double clearance_m = 0.5;
};

enum class TrackState { kSearching, kTracking, kCoasting, kLost };

struct TrackInput {
  double stamp_s = 0;
  TrackState state = TrackState::kSearching;
  double time_since_measurement_s = 0;
};
struct PoseInput {
  double stamp_s = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();             ///< UAV in UGV base_link
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< UAV body -> UGV base_link
};
struct UgvMotionInput {
  double stamp_s = 0;
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< UGV velocity in its base_link
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< UGV angular velocity in its base_link
};
enum class PathState { kValid, kPartial, kBlocked, kInvalid };
struct PathInput {
  double stamp_s = 0;
  PathState state = PathState::kValid;
  std::string reason;
};
/// The points of the latest cloud, already in UGV base_link.
struct CloudInput {
  double stamp_s = 0;
  std::vector<Eigen::Vector3f> points;
};
/// The follower's setpoint: UAV body FLU velocity (yaw only, as the follower gives it) and yaw rate.
struct SetpointInput {
  double stamp_s = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw_rate = 0;
  bool hold = false;
  std::string reason;
};

struct SafetyInputs {
  std::optional<SetpointInput> setpoint;
  std::optional<TrackInput> track;
  std::optional<PoseInput> uav_pose;
  std::optional<UgvMotionInput> ugv;
  std::optional<PathInput> path;
  const CloudInput* cloud = nullptr;  ///< null: none received yet
  std::optional<std::string> operator_hold;  ///< the operator's reason
};

struct SafetyDecision {
  bool hold = true;
  HoldCause cause = HoldCause::kNone;
  std::string reason;  ///< "" when passed
};

class SafetyGate {
 public:
  explicit SafetyGate(const SafetyParams& params) : params_(params) {}
  SafetyDecision evaluate(const SafetyInputs& inputs, double now_s) const;
  /// Where the setpoint takes the UAV in horizon_s, relative to the UGV (p(h) above).
  Eigen::Vector3d predicted_position(const PoseInput& pose, const UgvMotionInput& ugv,
                                     const Eigen::Vector3d& body_velocity) const;

 private:
  std::optional<SafetyDecision> check_inputs(const SafetyInputs& in, double now_s) const;
  std::optional<SafetyDecision> check_geometry(const SafetyInputs& in, double now_s) const;

  SafetyParams params_;
};

}  // namespace flisp::mavlink_bridge

// ugv/trajectory_follower: the UGV's trajectory generation and outer loop
// (paper section IV-C) as a component. Each path (poses in the LiDAR frame at
// the scan's stamp) is mapped into odom with the odometry at that stamp and
// the base_link -> LiDAR mount, and replanned from the state commanded now: a
// minimum-jerk trajectory (or, with cruise.enabled, a constant-speed cruise).
// A timer runs the feed-forward PD controller on the odometry and publishes
// cmd_vel in base_link; it holds when the path says stop or an input is stale,
// after braking to rest within limits.max_brake_mps2 (ugv_stop_ramp.h).
// docs/components/trajectory_follower.md.
#include <memory>
#include <optional>
#include <string>

#include "components/controllers/component/follower_messages.h"
#include "components/controllers/hold_decision.h"
#include "components/controllers/operator_pause.h"
#include "components/controllers/ugv_pd_controller.h"
#include "components/controllers/ugv_stop_ramp.h"
#include "components/trajectory/cruise_trajectory.h"
#include "components/trajectory/minimum_jerk_trajectory.h"
#include "components/trajectory/path_ahead.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/operator.h"
#include "flisp/msg/path.h"
#include "flisp/msg/velocity.h"

namespace flisp::control {

struct UgvFollowerParams {
  double rate_hz = 20.0;
  double path_timeout_s = 1.0;
  double odometry_timeout_s = 0.5;
  double max_stamp_gap_s = 0.2;
  double min_gap_m = 0.5;
  Mount mount{0.3, 0.0, 1.1, 0.0, 0.0, 0.0};
  double max_accel_mps2 = 0.4;
  double max_brake_mps2 = 1.2;
  UgvControllerParams controller;
  bool cruise = false;
  double cruise_speed_mps = 0.8;
  double trajectory_period_s = 0.5;
  double trajectory_step_s = 0.5;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string lidar_frame = "os_lidar";
  OperatorPauseParams operator_pause;

  void declare(core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "cmd_vel rate [Hz]").range(20.0, 500.0);
    d.field("path_timeout_s", path_timeout_s, "hold when the newest path is older than this [s]")
        .range(0.05, 60.0);
    d.field("odometry_timeout_s", odometry_timeout_s, "hold when the odometry is older than this [s]")
        .range(0.01, 10.0);
    d.field("max_stamp_gap_s", max_stamp_gap_s,
            "largest gap between a path's stamp and the odometry used to place it [s]")
        .range(0.001, 5.0);
    d.field("min_gap_m", min_gap_m, "waypoints closer than this to the commanded position are skipped [m]")
        .range(0.0, 10.0);
    d.field("mount.x_m", mount.x_m, "LiDAR origin in base_link [m]").range(-10.0, 10.0);
    d.field("mount.y_m", mount.y_m, "LiDAR origin in base_link [m]").range(-10.0, 10.0);
    d.field("mount.z_m", mount.z_m, "LiDAR origin in base_link [m]").range(-10.0, 10.0);
    d.field("mount.roll_rad", mount.roll_rad, "LiDAR frame in base_link, R = Rz Ry Rx [rad]").range(-3.1416, 3.1416);
    d.field("mount.pitch_rad", mount.pitch_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    d.field("mount.yaw_rad", mount.yaw_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    d.field("limits.max_speed_mps", controller.max_speed_mps, "trajectory and command speed limit [m/s]")
        .range(0.01, 20.0);
    d.field("limits.max_accel_mps2", max_accel_mps2, "trajectory acceleration limit [m/s^2]").range(0.01, 20.0);
    d.field("limits.max_brake_mps2", max_brake_mps2,
            "deceleration of the stop a hold commands, from the last tracking command to rest "
            "[m/s^2]")
        .range(0.01, 20.0);
    d.field("limits.max_yaw_rate_rps", controller.max_yaw_rate_rps, "command yaw-rate limit [rad/s]")
        .range(0.01, 10.0);
    d.field("limits.max_reverse_speed_mps", controller.max_reverse_speed_mps,
            "command reverse speed limit (0: never reverse) [m/s]")
        .range(0.0, 20.0);
    d.field("gains.kp_along", controller.kp_along, "along-track error -> speed [1/s]").range(0.0, 20.0);
    d.field("gains.kp_cross", controller.kp_cross, "cross-track error x speed -> yaw rate [1/m^2]").range(0.0, 20.0);
    d.field("gains.kp_heading", controller.kp_heading, "heading error -> yaw rate [1/s]").range(0.0, 20.0);
    d.field("gains.kd_speed", controller.kd_speed, "speed error -> speed").range(0.0, 5.0);
    d.field("gains.kd_yaw_rate", controller.kd_yaw_rate, "yaw-rate error -> yaw rate").range(0.0, 5.0);
    d.field("cruise.enabled", cruise, "constant-speed cruise instead of minimum-jerk");
    d.field("cruise.speed_mps", cruise_speed_mps, "cruise speed [m/s]").range(0.01, 20.0);
    d.field("trajectory_period_s", trajectory_period_s, "how often the trajectory is published [s]")
        .range(0.05, 60.0);
    d.field("trajectory_step_s", trajectory_step_s, "sample spacing of the published trajectory [s]")
        .range(0.01, 10.0);
    d.field("frames.odom", odom_frame, "odometry frame").non_empty();
    d.field("frames.base", base_frame, "vehicle body frame of cmd_vel").non_empty();
    d.field("frames.lidar", lidar_frame, "frame of the paths (also accepted: frames.odom)").non_empty();
    d.field("operator.vehicle", operator_pause.vehicle,
            "OperatorCommands for this target (or for \"\": every receiver) pause and resume it").non_empty();
    d.field("operator.max_command_age_s", operator_pause.max_command_age_s,
            "older OperatorCommands are ignored [s]").range(0.1, 3600.0);
  }
  std::string validate() const { return ""; }
};

class UgvTrajectoryFollower : public core::Component {
 public:
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                      core::WhenBusy::kKeepLatest};
  // Every command counts (a pause right before a resume): queued.
  static constexpr core::QoS kOperatorQoS{core::Reliability::kReliable, core::Durability::kVolatile, 10,
                                          core::WhenBusy::kQueue};

  explicit UgvTrajectoryFollower(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<UgvFollowerParams>()),
        stop_(params_.max_brake_mps2) {
    cmd_out_ = declare_output<msg::VelocitySetpoint>("cmd_vel");
    trajectory_out_ = declare_output<msg::Path>("trajectory", kPathQoS);
    declare_input<msg::Odometry>(
        "odometry", [this](const core::MessagePtr<msg::Odometry>& m) { on_odometry(m); },
        kSecondaryQoS);
    declare_input<msg::Path>("path", [this](const core::MessagePtr<msg::Path>& m) { on_path(*m); }, kPathQoS);
    declare_input<msg::OperatorCommand>(
        "operator_command", [this](const core::MessagePtr<msg::OperatorCommand>& m) { on_operator(*m); },
        kOperatorQoS);
    declare_timer("control", 1.0 / params_.rate_hz, [this] { control(); });
    declare_timer("publish_trajectory", params_.trajectory_period_s, [this] { publish_trajectory(); });
  }

 private:
  double age_s(core::TimeNs stamp) const { return core::ns_to_seconds(clock().now() - stamp); }

  // The state a new plan starts from: the commanded one while tracking,
  // otherwise the vehicle's own (from the odometry), at rest in acceleration.
  trajectory::TrajectoryState commanded_state() const {
    if (trajectory_ && !holding_) return trajectory_->sample(age_s(trajectory_start_));
    trajectory::TrajectoryState state;
    const Eigen::Isometry3d pose = isometry_of(latest_->pose());
    state.position = Eigen::Vector3d(pose.translation().x(), pose.translation().y(), 0.0);
    const auto& v = latest_->twist().linear();
    const Eigen::Vector3d velocity = pose.linear() * Eigen::Vector3d(v.x(), v.y(), 0.0);
    state.velocity = Eigen::Vector3d(velocity.x(), velocity.y(), 0.0);
    state.yaw_rad = yaw_of(latest_->pose().orientation());
    return state;
  }

  void on_odometry(const core::MessagePtr<msg::Odometry>& odometry) {
    odometry_.add(odometry);
    if (!latest_ || core::stamp_of(*odometry) >= core::stamp_of(*latest_)) latest_ = odometry;
  }

  void on_path(const msg::Path& path) {
    const core::TimeNs stamp = core::stamp_of(path);
    last_path_ = stamp;
    problem_ = path_problem(path);
    if (!problem_.empty()) return trajectory_.reset();
    Eigen::Isometry3d odom_from_path = Eigen::Isometry3d::Identity();
    const std::string frame = path.header().frame_id().to_string();
    if (frame == params_.lidar_frame) {
      // The odometry at the scan: the newest sample at or before the stamp.
      const auto odom = odometry_.latest_before(stamp + 1);
      if (!odom || core::ns_to_seconds(stamp - core::stamp_of(*odom)) > params_.max_stamp_gap_s) {
        problem_ = "no odometry within max_stamp_gap_s of the path's stamp";
        return trajectory_.reset();
      }
      odom_from_path = isometry_of(odom->pose()) * params_.mount.transform();
 } else if (frame != params_.odom_frame) {
      problem_ = "path in frame '" + frame + "', expected '" + params_.lidar_frame +
                 "' or '" + params_.odom_frame + "'";
      return trajectory_.reset();
    }
    if (!latest_) return;
    std::vector<Eigen::Vector3d> points = positions_in(path, odom_from_path);
    for (Eigen::Vector3d& p : points) p.z() = 0.0;  // the odometry is planar
    const trajectory::TrajectoryState start = commanded_state();
    const std::vector<Eigen::Vector3d> ahead = trajectory::path_ahead(points, start.position, params_.min_gap_m);
    const core::TimeNs now = clock().now();
    if (ahead.empty()) return trajectory_.reset();
    const trajectory::Limits limits{params_.controller.max_speed_mps, params_.max_accel_mps2};
    if (params_.cruise) {
      trajectory::CruiseOptions options;
      options.speed_mps = params_.cruise_speed_mps;
      options.limits = limits;
      options.max_yaw_rate_rps = params_.controller.max_yaw_rate_rps;
      auto cruise = std::make_unique<trajectory::CruiseTrajectory>(start, ahead, options);
      if (cruise->speed_limited_by() != cruise_note_) {
        cruise_note_ = cruise->speed_limited_by();
        if (!cruise_note_.empty()) {
          log().warn(core::cat("cruise at ", cruise->cruise_speed_mps(), " m/s: ", cruise_note_));
        }
      }
      trajectory_ = std::move(cruise);
    } else {
      trajectory::MinimumJerkOptions options;
      options.limits = limits;
      auto jerk = std::make_unique<trajectory::MinimumJerkTrajectory>(start, ahead, options);
      if (!jerk->within_limits()) log().warn("minimum-jerk reallocation did not reach the limits");
      trajectory_ = std::move(jerk);
    }
    trajectory_start_ = now;
    holding_ = false;
  }

  void control() {
    FollowerInputs inputs;
    if (last_path_) inputs.path_age_s = age_s(*last_path_);
    inputs.path_problem = problem_;
    if (latest_) inputs.state_age_s = age_s(core::stamp_of(*latest_));
    inputs.have_trajectory = trajectory_ != nullptr;
    std::string reason = hold_reason(inputs, {params_.path_timeout_s, params_.odometry_timeout_s});
    // The operator's pause is one more reason to stop, braked like the others.
    if (reason.empty() && pause_.paused()) reason = pause_.reason();
    msg::VelocitySetpoint setpoint;
    setpoint.header().frame_id(params_.base_frame);
    const core::TimeNs now = clock().now();
    setpoint.header().stamp(core::to_msg_time(now));
    log_hold_change(log(), hold_note_, reason);
    hold_note_ = reason;
    if (!reason.empty()) {
      holding_ = true;
      // Moving: brake within the limit first (hold false, the reason prefixed
      // "braking: "), then hold at rest.
      if (const std::optional<UgvCommand> braking = stop_.brake(core::ns_to_seconds(now))) {
        setpoint.linear().x(braking->forward_mps);
        setpoint.angular().z(braking->yaw_rate_rps);
        setpoint.reason("braking: " + reason);
        return cmd_out_.publish(std::move(setpoint));
      }
      setpoint.hold(true);
      setpoint.reason(reason);
      return cmd_out_.publish(std::move(setpoint));
    }
    const Eigen::Isometry3d pose = isometry_of(latest_->pose());
    const UgvState state{pose.translation().x(), pose.translation().y(),
                         yaw_of(latest_->pose().orientation()), latest_->twist().linear().x(),
                         latest_->twist().angular().z()};
    const UgvCommand command =
        ugv_command(trajectory_->sample(age_s(trajectory_start_)), state, params_.controller);
    stop_.track(command, core::ns_to_seconds(now));
    setpoint.linear().x(command.forward_mps);
    setpoint.angular().z(command.yaw_rate_rps);
    cmd_out_.publish(std::move(setpoint));
  }

  // The operator's pause and resume (operator_pause.h).
  void on_operator(const msg::OperatorCommand& command) {
    const OperatorOrderKind kind = command.action() == msg::OPERATOR_HOLD     ? OperatorOrderKind::kPause
                                   : command.action() == msg::OPERATOR_RESUME ? OperatorOrderKind::kResume
                                                                              : OperatorOrderKind::kOther;
    const std::string change = pause_.apply(command.target(), kind, command.source(), command.reason(),
                                            age_s(core::stamp_of(command)));
    if (!change.empty()) log().info(change);
  }

  void publish_trajectory() {
    if (!trajectory_ || holding_) return;
    trajectory_out_.publish(
        trajectory_path(*trajectory_, params_.trajectory_step_s, params_.odom_frame, trajectory_start_));
  }

  UgvFollowerParams params_;
  UgvStopRamp stop_;
  core::Output<msg::VelocitySetpoint> cmd_out_;
  core::Output<msg::Path> trajectory_out_;
  core::StampedHistory<msg::Odometry> odometry_{256};
  core::MessagePtr<msg::Odometry> latest_;
  std::optional<core::TimeNs> last_path_;
  std::string problem_;
  std::unique_ptr<trajectory::Trajectory> trajectory_;
  core::TimeNs trajectory_start_ = 0;
  bool holding_ = true;
  OperatorPause pause_{params_.operator_pause};
  std::string hold_note_;
  std::string cruise_note_;
};

}  // namespace flisp::control

FLISP_REGISTER_COMPONENT("ugv/trajectory_follower", flisp::control::UgvTrajectoryFollower,
                         "UGV minimum-jerk / cruise trajectory from paths, feed-forward PD to cmd_vel")

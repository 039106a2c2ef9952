// uav/trajectory_follower: the UAV's trajectory generation and outer loop
// (paper section IV-C) as a component. Each UAV path (poses in the UGV's LiDAR
// frame at the scan's stamp) is mapped into the UGV's odom with the UGV
// odometry at that stamp and the base_link -> LiDAR mount, and replanned from
// the state commanded now as a cubic non-uniform B-spline with eq. 40's
// curvature-aware time allocation. A timer runs the feed-forward PD
// controller on the UAV's state in odom and publishes velocity setpoints in the
// UAV's body frame; it holds when the path says stop or an input is stale.
// `uav_pose` is either in odom, or the UAV relative to the UGV's base_link (the
// gimbal tracker's estimate; sim/uav_tracker in simulation), composed with the
// UGV odometry nearest its stamp. With `sync` the reference is not timed by
// the spline alone but kept level with the UGV along the path
// (progress_sync.h). docs/components/trajectory_follower.md.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "components/controllers/component/follower_messages.h"
#include "components/controllers/component/nearest_stamp.h"
#include "components/controllers/hold_decision.h"
#include "components/controllers/path_progress.h"
#include "components/controllers/progress_sync.h"
#include "components/controllers/uav_pd_controller.h"
#include "components/controllers/uav_state_in_odom.h"
#include "components/trajectory/bspline_trajectory.h"
#include "components/trajectory/path_ahead.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"
#include "flisp/msg/velocity.h"

namespace flisp::control {

struct UavFollowerParams {
  double rate_hz = 20.0;
  double path_timeout_s = 1.0;
  double pose_timeout_s = 0.5;
  double max_stamp_gap_s = 0.2;
  double max_yaw_sigma_rad = 0.6;
  double min_gap_m = 0.5;
  Mount mount{0.3, 0.0, 1.1, 0.0, 0.0, 0.0};
  double max_speed_mps = 2.0;
  double max_accel_mps2 = 1.5;
  double k_curv = 8.0;
  double p_curv = 1.5;
  UavControllerParams controller;
  bool sync_enabled = true;
  ProgressSyncParams sync;
  double trajectory_period_s = 0.5;
  double trajectory_step_s = 0.5;
  std::string uav_pose_reference = "odom";  ///< odom | ugv_base
  std::string yaw_reference = "flight";     ///< flight | path
  std::string odom_frame = "odom";
  std::string lidar_frame = "os_lidar";
  std::string uav_body_frame = "base_link";

  void declare(core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "setpoint rate [Hz]").range(20.0, 500.0);
    d.field("path_timeout_s", path_timeout_s, "hold when the newest path is older than this [s]")
        .range(0.05, 60.0);
    d.field("pose_timeout_s", pose_timeout_s, "hold when uav_pose is older than this [s]")
        .range(0.01, 10.0);
    d.field("max_stamp_gap_s", max_stamp_gap_s,
            "largest gap between a path's or uav_pose's stamp and the UGV odometry placing it [s]")
        .range(0.001, 5.0);
    d.field("max_yaw_sigma_rad", max_yaw_sigma_rad,
            "hold when uav_pose's yaw std. dev. (pose_covariance[35]) is above this: the body-frame "
            "setpoints are turned by that yaw, so an unknown one could send the UAV anywhere [rad]")
        .range(0.01, 3.2);
    d.field("uav_pose_reference", uav_pose_reference,
            "odom: uav_pose is the UAV in frames.odom; ugv_base: the UAV relative to the UGV's "
            "base_link (the gimbal tracker), composed with ugv_odometry")
        .one_of({"odom", "ugv_base"});
    d.field("min_gap_m", min_gap_m, "waypoints closer than this to the commanded position are skipped [m]")
        .range(0.0, 10.0);
    d.field("mount.x_m", mount.x_m, "UGV LiDAR origin in the UGV's base_link [m]").range(-10.0, 10.0);
    d.field("mount.y_m", mount.y_m, "as x_m [m]").range(-10.0, 10.0);
    d.field("mount.z_m", mount.z_m, "as x_m [m]").range(-10.0, 10.0);
    d.field("mount.roll_rad", mount.roll_rad, "LiDAR frame in base_link, R = Rz Ry Rx [rad]").range(-3.1416, 3.1416);
    d.field("mount.pitch_rad", mount.pitch_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    d.field("mount.yaw_rad", mount.yaw_rad, "as roll_rad [rad]").range(-3.1416, 3.1416);
    d.field("limits.max_speed_mps", max_speed_mps, "trajectory speed limit (3D norm) [m/s]").range(0.01, 20.0);
    d.field("limits.max_accel_mps2", max_accel_mps2, "trajectory acceleration limit [m/s^2]").range(0.01, 20.0);
    d.field("limits.max_horizontal_speed_mps", controller.max_horizontal_speed_mps,
            "setpoint horizontal speed limit [m/s]").range(0.01, 20.0);
    d.field("limits.max_up_speed_mps", controller.max_up_speed_mps, "setpoint climb limit [m/s]").range(0.01, 20.0);
    d.field("limits.max_down_speed_mps", controller.max_down_speed_mps, "setpoint descent limit [m/s]")
        .range(0.01, 20.0);
    d.field("limits.max_yaw_rate_rps", controller.max_yaw_rate_rps, "setpoint yaw-rate limit [rad/s]")
        .range(0.01, 10.0);
    d.field("time_scaling.k_curv", k_curv, "eq. 40 gain").range(0.0, 100.0);
    d.field("time_scaling.p", p_curv, "eq. 40 exponent").range(0.1, 10.0);
    d.field("gains.kp", controller.kp, "position error -> velocity [1/s]").range(0.0, 20.0);
    d.field("gains.kd", controller.kd, "velocity error -> velocity").range(0.0, 5.0);
    d.field("gains.kp_yaw", controller.kp_yaw, "yaw error -> yaw rate [1/s]").range(0.0, 20.0);
    d.field("track_yaw", controller.track_yaw, "turn to yaw_reference (false: keep the yaw)");
    d.field("yaw_reference", yaw_reference,
            "flight: the heading of the trajectory's motion; path: the UAV path's direction at "
            "the reference, so a UAV that flies back or sideways to its place keeps its rear (the "
            "gimbal tracker's marker) towards the UGV following it")
        .one_of({"flight", "path"});
    d.field("sync.enabled", sync_enabled,
            "keep the reference level with the UGV along the path (false: the spline's own timing, "
            "for a UAV flying alone)");
    d.field("sync.lead_window_m", sync.lead_window_m,
            "the reference stops this far ahead of its target lead, and catches up fastest this far "
            "behind [m]")
        .range(0.05, 20.0);
    d.field("sync.target_lead_m", sync.target_lead_m,
            "where the reference belongs along the path, ahead of the UGV's base_link [m]")
        .range(-20.0, 20.0);
    d.field("sync.catch_up_rate", sync.catch_up_rate,
            "largest rate of the spline's time when behind (within the trajectory limits); 1: never "
            "faster than the spline's own timing")
        .range(1.0, 5.0);
    d.field("trajectory_period_s", trajectory_period_s, "how often the trajectory is published [s]")
        .range(0.05, 60.0);
    d.field("trajectory_step_s", trajectory_step_s, "sample spacing of the published trajectory [s]")
        .range(0.01, 10.0);
    d.field("frames.odom", odom_frame, "the UGV's odometry frame, where the trajectories are")
        .non_empty();
    d.field("frames.lidar", lidar_frame, "frame of the paths (also accepted: frames.odom)").non_empty();
    d.field("frames.uav_body", uav_body_frame,
            "header.frame_id of the setpoints: the UAV's body frame (FLU velocity)")
        .non_empty();
  }
  std::string validate() const { return ""; }
};

class UavTrajectoryFollower : public core::Component {
 public:
  static constexpr core::QoS kPathQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                      core::WhenBusy::kKeepLatest};

  explicit UavTrajectoryFollower(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<UavFollowerParams>()),
        relative_to_ugv_(params_.uav_pose_reference == "ugv_base"),
        yaw_along_path_(params_.yaw_reference == "path") {
    setpoint_out_ = declare_output<msg::VelocitySetpoint>("setpoint");
    trajectory_out_ = declare_output<msg::Path>("trajectory", kPathQoS);
    declare_input<msg::Odometry>(
        "ugv_odometry", [this](const core::MessagePtr<msg::Odometry>& m) { on_ugv_odometry(m); },
        kSecondaryQoS);
    declare_input<msg::Odometry>("uav_pose",
                                 [this](const core::MessagePtr<msg::Odometry>& m) { uav_poses_.add(m); });
    declare_input<msg::Path>("path", [this](const core::MessagePtr<msg::Path>& m) { on_path(*m); }, kPathQoS);
    declare_timer("control", 1.0 / params_.rate_hz, [this] { control(); });
    declare_timer("publish_trajectory", params_.trajectory_period_s, [this] { publish_trajectory(); });
  }

 private:
  double age_s(core::TimeNs stamp) const { return core::ns_to_seconds(clock().now() - stamp); }

  void on_ugv_odometry(const core::MessagePtr<msg::Odometry>& odometry) {
    ugv_odometry_.add(odometry);
  }

  struct Measurement {
    core::MessagePtr<msg::Odometry> pose;  ///< the newest uav_pose stamped before now
    std::optional<UavState> state;         ///< the UAV in odom, from it
    std::string problem;                   ///< why there is a pose but no state
  };

  // The UAV in odom (where the trajectories are), from the newest uav_pose
  // stamped before now (the same on every lock-step run).
  Measurement measure() const {
    Measurement m;
    const core::TimeNs now = clock().now();
    m.pose = uav_poses_.latest_before(now);
    if (!m.pose) return m;
    const double yaw_variance = m.pose->pose_covariance()[35];
    if (!(yaw_variance <= params_.max_yaw_sigma_rad * params_.max_yaw_sigma_rad)) {
      m.problem = core::cat("yaw unknown (std. dev. ", std::sqrt(yaw_variance),
                            " rad, max_yaw_sigma_rad ", params_.max_yaw_sigma_rad, ")");
      return m;
    }
    Eigen::Isometry3d odom_from_reference = Eigen::Isometry3d::Identity();
    if (relative_to_ugv_) {
      const core::TimeNs stamp = core::stamp_of(*m.pose);
      const auto odometry = nearest_before(ugv_odometry_, stamp, now);
      if (!odometry ||
          std::abs(core::ns_to_seconds(stamp - core::stamp_of(*odometry))) > params_.max_stamp_gap_s) {
        m.problem = "no UGV odometry within max_stamp_gap_s of uav_pose's stamp";
        return m;
      }
      odom_from_reference = isometry_of(odometry->pose());
    }
    const auto& v = m.pose->twist().linear();  // in the UAV's body frame (child_frame_id)
    m.state = uav_state_in_odom(odom_from_reference, isometry_of(m.pose->pose()),
                                Eigen::Vector3d(v.x(), v.y(), v.z()));
    return m;
  }

  // Moves the reference's time tau on to now at the rate set at the last tick.
  void advance_reference() {
    const core::TimeNs now = clock().now();
    tau_ = std::min(tau_ + rate_ * core::ns_to_seconds(now - reference_time_), trajectory_->duration_s());
    reference_time_ = now;
  }

  // The rate of tau from the reference's lead over the UGV along the path;
  // 1 without sync or where the path has no horizontal extent. Without UGV
  // odometry the UGV's progress is unknown: the reference waits (0).
  double sync_rate() {
    if (!params_.sync_enabled || !progress_.usable()) return 1.0;
    const auto ugv = ugv_odometry_.latest_before(clock().now());
    if (!ugv) {
      if (!sync_blind_) log().warn("sync: no UGV odometry, the reference waits");
      sync_blind_ = true;
      return 0.0;
    }
    sync_blind_ = false;
    const trajectory::TrajectoryState reference = trajectory_->sample(tau_);
    const Eigen::Vector3d ugv_position = isometry_of(ugv->pose()).translation();
    const double lead = progress_.arc_length_of(reference.position) - progress_.arc_length_of(ugv_position);
    return rate_within_limits(progress_rate(lead, params_.sync), reference,
                              {params_.max_speed_mps, params_.max_accel_mps2});
  }

  // The state a new plan starts from: the commanded one while tracking (the
  // spline's own at tau, not scaled by the rate: the new spline is passed at
  // the same rate, so the reference's velocity goes on without a jump),
  // otherwise the UAV's own, at rest in acceleration; none without either.
  std::optional<trajectory::TrajectoryState> commanded_state() const {
    if (trajectory_ && !holding_) return trajectory_->sample(tau_);
    const std::optional<UavState> measured = measure().state;
    if (!measured) return std::nullopt;
    trajectory::TrajectoryState state;
    state.position = measured->position;
    state.velocity = measured->velocity;
    state.yaw_rad = measured->yaw_rad;
    return state;
  }

  void on_path(const msg::Path& path) {
    const core::TimeNs stamp = core::stamp_of(path);
    last_path_ = stamp;
    problem_ = path_problem(path);
    if (!problem_.empty()) return trajectory_.reset();
    Eigen::Isometry3d odom_from_path = Eigen::Isometry3d::Identity();
    const std::string frame = path.header().frame_id().to_string();
    if (frame == params_.lidar_frame) {
      const auto odom = ugv_odometry_.latest_before(stamp + 1);
      if (!odom || core::ns_to_seconds(stamp - core::stamp_of(*odom)) > params_.max_stamp_gap_s) {
        problem_ = "no UGV odometry within max_stamp_gap_s of the path's stamp";
        return trajectory_.reset();
      }
      odom_from_path = isometry_of(odom->pose()) * params_.mount.transform();
    } else if (frame != params_.odom_frame) {
      problem_ = "path in frame '" + frame + "', expected '" + params_.lidar_frame + "' or '" +
                 params_.odom_frame + "'";
      return trajectory_.reset();
    }
    if (trajectory_ && !holding_) advance_reference();
    const std::optional<trajectory::TrajectoryState> start = commanded_state();
    if (!start) return;
    const std::vector<Eigen::Vector3d> in_odom = positions_in(path, odom_from_path);
    const std::vector<Eigen::Vector3d> ahead = trajectory::path_ahead(in_odom, start->position, params_.min_gap_m);
    if (ahead.empty()) return trajectory_.reset();
    trajectory::BSplineOptions options;
    options.limits = {params_.max_speed_mps, params_.max_accel_mps2};
    options.k_curv = params_.k_curv;
    options.p_curv = params_.p_curv;
    auto spline = std::make_unique<trajectory::BSplineTrajectory>(*start, ahead, options);
    if (!spline->within_limits()) log().warn("B-spline time scaling did not reach the limits");
    trajectory_ = std::move(spline);
    progress_ = PathProgress(in_odom);
    tau_ = 0.0;
    reference_time_ = clock().now();
    rate_ = sync_rate();
    holding_ = false;
  }

  void control() {
    FollowerInputs inputs;
    if (last_path_) inputs.path_age_s = age_s(*last_path_);
    inputs.path_problem = problem_;
    // The UAV's pose drives the loop; the UGV odometry places paths (a stale
    // one shows up as a path problem on the next path) and, relative to the
    // UGV, the pose.
    const Measurement measured = measure();
    if (measured.pose) inputs.state_age_s = age_s(core::stamp_of(*measured.pose));
    inputs.state_problem = measured.problem;
    inputs.have_trajectory = trajectory_ != nullptr;
    const std::string reason = hold_reason(inputs, {params_.path_timeout_s, params_.pose_timeout_s});
    msg::VelocitySetpoint setpoint;
    setpoint.header().frame_id(params_.uav_body_frame);
    setpoint.header().stamp(core::to_msg_time(clock().now()));
    log_hold_change(log(), hold_note_, reason);
    hold_note_ = reason;
    if (!reason.empty()) {
      holding_ = true;
      reference_time_ = clock().now();  // tau does not run on while holding
      setpoint.hold(true);
      setpoint.reason(reason);
      return setpoint_out_.publish(std::move(setpoint));
    }
    advance_reference();
    rate_ = sync_rate();
    trajectory::TrajectoryState reference = at_rate(trajectory_->sample(tau_), rate_);
    if (yaw_along_path_ && progress_.usable()) {
      reference.yaw_rad = progress_.heading_at(progress_.arc_length_of(reference.position));
      reference.yaw_rate_rps = 0.0;  // the path's bends are followed by the yaw error alone
    }
    const UavCommand command = uav_command(reference, *measured.state, params_.controller);
    // From odom into the UAV's body: right in the world however far odom has
    // drifted from it, since the UAV turns it by its own yaw.
    const Eigen::Vector3d linear = odom_to_body_velocity(command.linear, measured.state->yaw_rad);
    setpoint.linear().x(linear.x());
    setpoint.linear().y(linear.y());
    setpoint.linear().z(linear.z());
    setpoint.angular().z(command.yaw_rate_rps);
    setpoint_out_.publish(std::move(setpoint));
  }

  void publish_trajectory() {
    if (!trajectory_ || holding_) return;
    // Stamped as if tau went on at the spline's own pace from the last tick.
    trajectory_out_.publish(trajectory_path(*trajectory_, params_.trajectory_step_s, params_.odom_frame,
                                            reference_time_ - core::seconds_to_ns(tau_)));
  }

  UavFollowerParams params_;
  bool relative_to_ugv_;  ///< uav_pose_reference ugv_base
  bool yaw_along_path_;   ///< yaw_reference path
  core::Output<msg::VelocitySetpoint> setpoint_out_;
  core::Output<msg::Path> trajectory_out_;
  core::StampedHistory<msg::Odometry> ugv_odometry_{256};
  core::StampedHistory<msg::Odometry> uav_poses_;
  std::optional<core::TimeNs> last_path_;
  std::string problem_;
  std::unique_ptr<trajectory::Trajectory> trajectory_;
  PathProgress progress_{{}};       ///< the trajectory's path in odom, to measure progress along it
  double tau_ = 0.0;                ///< the reference's time on trajectory_ [s]
  double rate_ = 1.0;               ///< d tau / dt since reference_time_
  core::TimeNs reference_time_ = 0; ///< when tau_ was last moved on
  bool sync_blind_ = false;         ///< sync without UGV odometry (logged once)
  bool holding_ = true;
  std::string hold_note_;
};

}  // namespace flisp::control

FLISP_REGISTER_COMPONENT("uav/trajectory_follower", flisp::control::UavTrajectoryFollower,
                         "UAV B-spline trajectory (eq. 40 time scaling) from paths, feed-forward PD to "
                         "body-frame setpoints")

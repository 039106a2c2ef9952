// uav/mavlink_bridge: the UAV's command bridge to PX4 over MAVLink 2 / UDP.
// A thin adapter: DDS messages become the library's inputs (mavlink_bridge.h),
// its frames go out on the socket (mavlink_udp_link.h), the vehicle's frames
// become vehicle_state, and the bridge's decisions become status and log
// lines. docs/components/mavlink_bridge.md.
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/component/mavlink_bridge_params.h"
#include "components/mavlink_bridge/mavlink_bridge.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"
#include "components/mavlink_bridge/mavlink_udp_link.h"
#include "components/mavlink_bridge/ned_to_enu.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/operator.h"
#include "flisp/msg/path.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/uav_bridge.h"
#include "flisp/msg/uav_track.h"
#include "flisp/msg/velocity.h"

namespace flisp::mavlink_bridge {

namespace {

double stamp_s(const msg::Header& h) { return core::ns_to_seconds(core::from_msg_time(h.stamp())); }

Eigen::Vector3d vec(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

void set_vec(msg::Vector3& out, const Eigen::Vector3d& v) {
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
}

TrackState track_state(msg::TrackState s) {
  switch (s) {
    case msg::TRACK_TRACKING: return TrackState::kTracking;
    case msg::TRACK_COASTING: return TrackState::kCoasting;
    case msg::TRACK_LOST: return TrackState::kLost;
    default: return TrackState::kSearching;
  }
}

PathState path_state(msg::PathStatus s) {
  switch (s) {
    case msg::PATH_VALID: return PathState::kValid;
    case msg::PATH_PARTIAL: return PathState::kPartial;
    case msg::PATH_BLOCKED: return PathState::kBlocked;
    default: return PathState::kInvalid;
  }
}

msg::OffboardPhase phase_msg(OffboardPhase p) {
  switch (p) {
    case OffboardPhase::kNoVehicle: return msg::OFFBOARD_NO_VEHICLE;
    case OffboardPhase::kStreaming: return msg::OFFBOARD_STREAMING;
    case OffboardPhase::kRequesting: return msg::OFFBOARD_REQUESTING;
    case OffboardPhase::kConfirming: return msg::OFFBOARD_CONFIRMING;
    case OffboardPhase::kOffboard: return msg::OFFBOARD_ACTIVE;
    case OffboardPhase::kRetryWait: return msg::OFFBOARD_RETRY_WAIT;
    case OffboardPhase::kLeftOffboard: return msg::OFFBOARD_LEFT;
  }
  return msg::OFFBOARD_NO_VEHICLE;
}

std::optional<OperatorOrder> order_of(msg::OperatorAction a) {
  switch (a) {
    case msg::OPERATOR_ARM: return OperatorOrder::kArm;
    case msg::OPERATOR_DISARM: return OperatorOrder::kDisarm;
    case msg::OPERATOR_HOLD: return OperatorOrder::kHold;
    case msg::OPERATOR_RESUME: return OperatorOrder::kResume;
    case msg::OPERATOR_ENTER_OFFBOARD: return OperatorOrder::kEnterOffboard;
  }
  return std::nullopt;
}

}  // namespace

class MavlinkBridgeComponent : public core::Component {
 public:
  static constexpr core::QoS kLatestQoS{core::Reliability::kReliable, core::Durability::kVolatile, 1,
                                        core::WhenBusy::kKeepLatest};
  // Operator orders are few and none may be skipped; volatile, so a late
  // joiner never acts on an old ARM.
  static constexpr core::QoS kOperatorQoS{core::Reliability::kReliable, core::Durability::kVolatile, 20,
                                          core::WhenBusy::kQueue};

  explicit MavlinkBridgeComponent(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<MavlinkBridgeComponentParams>()),
        bridge_(params_.bridge(), clock().now_seconds()),
        lidar_in_base_(mount()) {
    state_out_ = declare_output<msg::VehicleState>("vehicle_state");
    status_out_ = declare_output<msg::BridgeStatus>("status", kLatestQoS);
    commanded_out_ = declare_output<msg::VelocitySetpoint>("commanded");
    declare_input<msg::VelocitySetpoint>("setpoint", [this](const core::MessagePtr<msg::VelocitySetpoint>& m) { on_setpoint(*m); });
    declare_input<msg::Path>("path", [this](const core::MessagePtr<msg::Path>& m) {
      inputs().path = PathInput{stamp_s(m->header()), path_state(m->status()), m->reason()};
    }, kLatestQoS);
    if (params_.safety.use_track) {
      declare_input<msg::UavTrack>("track", [this](const core::MessagePtr<msg::UavTrack>& m) {
        inputs().track = TrackInput{stamp_s(m->header()), track_state(m->state()), m->time_since_measurement()};
      });
    }
    declare_input<msg::Odometry>("uav_pose", [this](const core::MessagePtr<msg::Odometry>& m) {
      const auto& q = m->pose().orientation();
      PoseInput pose;
      pose.stamp_s = stamp_s(m->header());
      pose.position = vec(m->pose().position());
      pose.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
      inputs().uav_pose = pose;
    });
    declare_input<msg::Odometry>("ugv_odometry", [this](const core::MessagePtr<msg::Odometry>& m) {
      inputs().ugv = UgvMotionInput{stamp_s(m->header()), vec(m->twist().linear()), vec(m->twist().angular())};
    });
    declare_input<msg::OperatorCommand>("operator", [this](const core::MessagePtr<msg::OperatorCommand>& m) {
      on_operator(*m);
    }, kOperatorQoS);
    if (params_.safety.use_cloud) {
      declare_input<msg::PointCloud>("cloud", [this](const core::MessagePtr<msg::PointCloud>& m) { on_cloud(*m); }, kLatestQoS);
    }
    declare_timer("stream", 1.0 / params_.rate_hz, [this] { stream(); });
    declare_timer("heartbeat", 1.0, [this] {
      if (link_) link_->send(bridge_.heartbeat());
    });
  }

  // Bound here, not at construction: `flisp check` and `flisp component
  // describe` construct components and must not take the port.
  void start() override {
    std::optional<mavlink::UdpPeer> vehicle;
    if (params_.vehicle_port != 0) vehicle = mavlink::UdpPeer{params_.vehicle_address, static_cast<uint16_t>(params_.vehicle_port)};
    link_ = std::make_unique<mavlink::UdpLink>(params_.bind_address, static_cast<uint16_t>(params_.bind_port), vehicle,
                                               [this](const mavlink::Frame& f) { bridge_.handle(f, clock().now_seconds()); });
    log().info(core::cat("MAVLink on udp ", params_.bind_address, ":", link_->local_port(), ", vehicle at ",
                         vehicle ? vehicle->address + ":" + std::to_string(vehicle->port) : "the first sender"));
  }
  void stop() override { link_.reset(); }

 private:
  SafetyInputs& inputs() { return bridge_.inputs(); }

  Eigen::Isometry3d mount() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(params_.mount_xyz_m[0], params_.mount_xyz_m[1], params_.mount_xyz_m[2]);
    t.linear() = (Eigen::AngleAxisd(params_.mount_rpy_rad[2], Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(params_.mount_rpy_rad[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(params_.mount_rpy_rad[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
  }

  void on_setpoint(const msg::VelocitySetpoint& m) {
    SetpointInput s;
    s.stamp_s = stamp_s(m.header());
    s.velocity = vec(m.linear());
    s.yaw_rate = m.angular().z();
    s.hold = m.hold();
    s.reason = m.reason();
    const std::string frame = m.header().frame_id().to_string();
    if (frame != params_.body_frame) {
      // Only the UAV's level body frame is mapped onto PX4's BODY_NED.
      s.hold = true;
      s.reason = "setpoint in frame '" + frame + "', expected '" + params_.body_frame + "'";
    }
    inputs().setpoint = s;
  }

  void on_operator(const msg::OperatorCommand& m) {
    const std::string who = m.source().empty() ? std::string("an unnamed operator") : m.source();
    if (!m.target().empty() && m.target() != params_.vehicle_name) return;  // another vehicle's
    const double age = clock().now_seconds() - stamp_s(m.header());
    const std::optional<OperatorOrder> order = order_of(m.action());
    if (!order) {
      log().warn(core::cat("operator command from ", who, " ignored: unknown action ", static_cast<int>(m.action())));
      return;
    }
    if (age > params_.operator_max_age_s) {
      log().warn(core::cat("operator ", order_name(*order), " from ", who, " ignored: stamped ", age, " s ago (operator_max_age_s ",
                           params_.operator_max_age_s, ")"));
      return;
    }
    bridge_.operator_order(*order, m.reason().empty() ? who : m.reason() + " (" + who + ")");
  }

  void on_cloud(const msg::PointCloud& m) {
    const std::string problem = m.is_bigendian() ? std::string("big-endian point data") : cloud::check_geometry(m);
    if (!problem.empty()) {
      if (problem != cloud_problem_) log().error("cloud not used: " + problem);
      cloud_problem_ = problem;
      return;
    }
    cloud_.stamp_s = stamp_s(m.header());
    cloud_.points.clear();
    const Eigen::Vector3d centre(params_.sphere_centre_m[0], params_.sphere_centre_m[1], params_.sphere_centre_m[2]);
    const double range_sq = params_.cloud_max_range_m * params_.cloud_max_range_m;
    try {
      cloud::for_each_xyz(m, [&](double x, double y, double z) {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return;
        const Eigen::Vector3d p = lidar_in_base_ * Eigen::Vector3d(x, y, z);
        if ((p - centre).squaredNorm() <= range_sq) cloud_.points.push_back(p.cast<float>());
      });
    } catch (const std::invalid_argument& e) {
      if (cloud_problem_ != e.what()) log().error(std::string("cloud not used: ") + e.what());
      cloud_problem_ = e.what();
      return;
    }
    cloud_problem_.clear();
    inputs().cloud = &cloud_;
  }

  void stream() {
    if (!link_) return;
    const double now = clock().now_seconds();
    link_->poll();
    for (const auto& datagram : bridge_.stream(now)) link_->send(datagram);
    for (const BridgeEvent& e : bridge_.take_events()) {
      if (e.warning) {
        log().warn(e.text);
      } else {
        log().info(e.text);
      }
    }
    publish_state(now);
    publish_status();
    publish_commanded();
  }

  // What was streamed to the vehicle this tick, as the follower's setpoints are
  // written (a hold: zero velocity with its reason), for monitors and recordings.
  void publish_commanded() {
    const LimitedSetpoint& sent = bridge_.last_setpoint();
    msg::VelocitySetpoint s;
    s.header().stamp(core::to_msg_time(clock().now()));
    s.header().frame_id(params_.body_frame);
    s.linear().x(sent.velocity.x());
    s.linear().y(sent.velocity.y());
    s.linear().z(sent.velocity.z());
    s.angular().z(sent.yaw_rate);
    s.hold(bridge_.decision().hold);
    s.reason(bridge_.decision().reason);
    commanded_out_.publish(std::move(s));
  }

  void publish_state(double now) {
    const VehicleView& v = bridge_.vehicle();
    msg::VehicleState s;
    s.header().stamp(core::to_msg_time(clock().now()));
    s.header().frame_id(params_.local_frame);
    s.link_alive(bridge_.link().alive());
    s.heartbeat_age(bridge_.link().heartbeat_age_s(now));
    if (v.heartbeat) {
      s.armed((v.heartbeat->base_mode & mavlink::kModeFlagSafetyArmed) != 0);
      s.offboard(mavlink::is_offboard(*v.heartbeat));
      s.custom_mode(v.heartbeat->custom_mode);
      s.base_mode(v.heartbeat->base_mode);
      s.system_status(v.heartbeat->system_status);
      s.system_status_name(mavlink::mav_state_name(v.heartbeat->system_status));
    }
    if (v.position) {
      s.position_valid(true);
      s.position_age(now - v.position_s);
      set_vec(s.position(), position_enu(*v.position));
      set_vec(s.velocity(), velocity_enu(*v.position));
    }
    if (v.attitude) {
      s.attitude_valid(true);
      const Eigen::Quaterniond q = orientation_enu(*v.attitude);
      s.orientation().x(q.x());
      s.orientation().y(q.y());
      s.orientation().z(q.z());
      s.orientation().w(q.w());
      set_vec(s.angular_velocity(), body_rates_flu(*v.attitude));
    } else {
      s.orientation().w(1.0);
    }
    s.last_ack_age(-1.0);
    if (v.ack) {
      s.last_ack_command(v.ack->command);
      s.last_ack_result(v.ack->result);
      s.last_ack_result_name(mavlink::mav_result_name(v.ack->result));
      s.last_ack_age(now - v.ack_s);
    }
    state_out_.publish(std::move(s));
  }

  void publish_status() {
    const BridgeCounters& c = bridge_.counters();
    const mavlink::ParserStats& p = link_->parser_stats();
    msg::BridgeStatus s;
    s.header().stamp(core::to_msg_time(clock().now()));
    s.hold(bridge_.decision().hold);
    s.hold_cause(cause_name(bridge_.decision().cause));
    s.reason(bridge_.decision().reason);
    s.phase(phase_msg(bridge_.sequencer().phase()));
    s.phase_reason(bridge_.sequencer().phase_reason());
    s.operator_armed(bridge_.operator_armed());
    s.setpoints_sent(c.setpoints_sent);
    s.holds_sent(c.holds_sent);
    s.refusals(c.refusals);
    s.speed_limited(c.speed_limited);
    s.accel_limited(c.accel_limited);
    s.frames_received(c.frames_received);
    std::uint64_t rejected = 0;
    for (const auto n : p.rejected) rejected += n;
    s.frames_rejected(rejected);
    s.frames_lost(p.lost_frames);
    status_out_.publish(std::move(s));
  }

  MavlinkBridgeComponentParams params_;
  MavlinkBridge bridge_;
  Eigen::Isometry3d lidar_in_base_;
  core::Output<msg::VehicleState> state_out_;
  core::Output<msg::BridgeStatus> status_out_;
  core::Output<msg::VelocitySetpoint> commanded_out_;
  std::unique_ptr<mavlink::UdpLink> link_;
  CloudInput cloud_;
  std::string cloud_problem_;
};

}  // namespace flisp::mavlink_bridge

FLISP_REGISTER_COMPONENT("uav/mavlink_bridge", flisp::mavlink_bridge::MavlinkBridgeComponent,
                         "UAV command bridge: setpoints through safety checks to PX4 over MAVLink/UDP, vehicle state back")

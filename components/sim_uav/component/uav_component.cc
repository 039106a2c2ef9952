// sim/uav: the simulated quadrotor (components/sim_uav/uav_model.h) in a world
// file's tunnel. Velocity setpoints in, ground-truth odometry and collision
// events out. docs/components/sim_uav.md.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "components/sim_uav/uav_model.h"
#include "components/sim_uav/uav_start.h"
#include "components/sim_world/config/world_parameter.h"
#include "components/sim_world/world_queries.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/velocity.h"

namespace flisp::sim {

struct SimUavParams {
  std::string world;
  bool start_override = false;
  StartPose start;
  double start_ahead_m = 0.0;
  UavModelParams model;
  double rate_hz = 100.0;
  std::string world_frame = "world";
  std::string body_frame = "base_link";

  void declare(core::ParameterDeclaration& d) {
    d.field("world", world, "world file (docs/worlds.md)").non_empty();
    d.field("start.override", start_override,
            "true: start at start.* instead of the world's uav_start");
    d.field("start.station_m", start.station_m, "start station along the centreline [m]")
        .range(0.0, 1e6);
    d.field("start.lateral_m", start.lateral_m, "start offset from the centreline, left > 0 [m]")
        .range(-100.0, 100.0);
    d.field("start.heading_rad", start.heading_rad,
            "start heading relative to the centreline's direction [rad]")
        .range(-7.0, 7.0);
    d.field("start.height_m", start.height_m, "start height above the floor [m]")
        .range(0.0, 100.0);
    d.field("start.ahead_m", start_ahead_m,
            "moves the start (the world's or start.*) this far along the centreline in the "
            "direction it faces: a UAV launched ahead of the UGV, where its gimbal sees it [m]")
        .range(-100.0, 100.0);
    UavLimits& l = model.limits;
    d.field("limits.horizontal_speed_mps", l.horizontal_speed_mps, "largest horizontal speed [m/s]")
        .range(0.1, 30.0);
    d.field("limits.up_speed_mps", l.up_speed_mps, "largest climb rate [m/s]").range(0.1, 10.0);
    d.field("limits.down_speed_mps", l.down_speed_mps, "largest descent rate [m/s]")
        .range(0.1, 10.0);
    d.field("limits.horizontal_accel_mps2", l.horizontal_accel_mps2,
            "largest horizontal acceleration [m/s^2]")
        .range(0.1, 30.0);
    d.field("limits.vertical_accel_mps2", l.vertical_accel_mps2,
            "largest vertical acceleration, up or down [m/s^2]")
        .range(0.1, 30.0);
    d.field("limits.yaw_rate_radps", l.yaw_rate_radps, "largest yaw rate [rad/s]").range(0.01, 10.0);
    d.field("tau_s", model.tau_s, "time constant of the velocity and yaw-rate response [s]")
        .range(0.01, 5.0);
    d.field("hover_timeout_s", model.hover_timeout_s,
            "no setpoint for this long: brake and hold position [s]")
        .range(0.05, 60.0);
    d.field("radius_m", model.radius_m, "collision sphere around the body centre [m]")
        .range(0.05, 2.0);
    d.field("hold_gain_per_s", model.hold_gain_per_s,
            "position hold: velocity command per metre of drift [1/s]")
        .range(0.1, 10.0);
    d.field("disturbance_mps2", model.disturbance_mps2,
            "std. dev. of a gust acceleration with 1 s correlation; 0: none [m/s^2]")
        .range(0.0, 5.0);
    d.field("seed", model.seed, "seed of the gusts (same seed, same run)");
    d.field("rate_hz", rate_hz, "physics steps and ground_truth messages per second [Hz]")
        .range(50.0, 1000.0);
    d.field("frames.world", world_frame, "world frame: ground truth, collisions, world setpoints")
        .non_empty();
    d.field("frames.body", body_frame, "body (FLU) frame: odometry twist, body setpoints")
        .non_empty();
  }
  std::string validate() const {
    if (world_frame == body_frame) return "frames.body must differ from frames.world";
    return "";
  }
};

class SimUav : public core::Component {
 public:
  // Ground truth is read by tests and the gimbal rig: reliable, only the newest matters.
  static constexpr core::QoS kTruthQoS{core::Reliability::kReliable, core::Durability::kVolatile,
                                       1, core::WhenBusy::kKeepLatest};
  // Collisions are rare events no reader may miss, late joiners included.
  static constexpr core::QoS kCollisionQoS{core::Reliability::kReliable,
                                           core::Durability::kTransientLocal, 20,
                                           core::WhenBusy::kQueue};

  explicit SimUav(core::ComponentContext& context)
      : Component(context),
        params_(declare_parameters<SimUavParams>()),
        queries_(load_world_parameter("sim/uav", params_.world)),
        model_(params_.model, start_pose().position, start_pose().yaw_rad,
               [this](const Eigen::Vector3d& c, double r, double t) {
                 return queries_.sphere_contact(c, r, t);
               }) {
    truth_out_ = declare_output<msg::Odometry>("ground_truth", kTruthQoS);
    collision_out_ = declare_output<msg::Collision>("collision", kCollisionQoS);
    declare_input<msg::VelocitySetpoint>(
        "setpoint", [this](const core::MessagePtr<msg::VelocitySetpoint>& m) { setpoints_.add(m); });
    declare_timer("physics", 1.0 / params_.rate_hz, [this] { step(); });
  }

 private:
  WorldPose start_pose() const {
    StartPose start = params_.start_override ? params_.start : queries_.world().uav_start;
    const double forward = std::cos(start.heading_rad) >= 0.0 ? 1.0 : -1.0;
    start.station_m = std::clamp(start.station_m + forward * params_.start_ahead_m, 0.0,
                                 queries_.world().end_station_m());
    return pose_of_start(queries_, start);
  }

  void on_setpoint(const msg::VelocitySetpoint& m) {
    UavSetpoint setpoint;
    const std::string frame = m.header().frame_id().to_string();
    if (frame == params_.world_frame) {
      setpoint.frame = UavSetpoint::Frame::kWorld;
    } else if (frame == params_.body_frame) {
      setpoint.frame = UavSetpoint::Frame::kBody;
    } else {
      // A sender's bug, not ours: say so once per frame name and keep flying.
      if (frame != rejected_frame_) {
        log().warn(core::cat("setpoint ignored: frame '", frame, "' is neither '",
                             params_.world_frame, "' nor '", params_.body_frame, "'"));
        rejected_frame_ = frame;
      }
      return;
    }
    setpoint.linear = {m.linear().x(), m.linear().y(), m.linear().z()};
    setpoint.yaw_rate_radps = m.angular().z();
    setpoint.hold = m.hold();
    // The hover timeout runs from the setpoint's stamp (the sender's clock,
    // the simulation's own in simulation).
    model_.command(setpoint, core::ns_to_seconds(core::stamp_of(m)));
  }

  void step() {
    const core::TimeNs now = clock().now();
    const double t = core::ns_to_seconds(now);
    // The clock's own steps drive the physics (simulated time in lockstep runs),
    // bounded so a stalled process does not integrate a huge leap.
    const double dt = last_step_ ? std::min(t - core::ns_to_seconds(*last_step_), 1.0)
                                 : 1.0 / params_.rate_hz;
    last_step_ = now;
    if (dt <= 0.0) return;
    // The newest setpoint stamped before this step (core/stamped_history.h:
    // whether one stamped at this very tick has arrived is a race).
    if (const auto setpoint = setpoints_.latest_before(now); setpoint && setpoint != applied_) {
      on_setpoint(*setpoint);
      applied_ = setpoint;
    }
    if (std::optional<Contact> contact = model_.step(dt, t)) {
      publish_collision(*contact, now);
    }
    publish_truth(now);
  }

  void publish_collision(const Contact& contact, core::TimeNs now) {
    msg::Collision c;
    c.header().stamp(core::to_msg_time(now));
    c.header().frame_id(params_.world_frame);
    c.body("uav");
    c.obstacle(contact.what);
    c.point().x(contact.point.x());
    c.point().y(contact.point.y());
    c.point().z(contact.point.z());
    c.penetration(contact.penetration_m);
    log().warn(core::cat("UAV crashed into ", contact.what, " at (", contact.point.x(), ", ",
                         contact.point.y(), ", ", contact.point.z(), ")"));
    collision_out_.publish(std::move(c));
  }

  void publish_truth(core::TimeNs now) {
    const UavState& s = model_.state();
    const Eigen::Quaterniond q = model_.orientation();
    const Eigen::Matrix3d world_from_body = q.toRotationMatrix();
    const Eigen::Vector3d v_body = world_from_body.transpose() * s.velocity;
    const Eigen::Vector3d w_body =
        world_from_body.transpose() * Eigen::Vector3d(0.0, 0.0, s.yaw_rate_radps);
    msg::Odometry o;
    o.header().stamp(core::to_msg_time(now));
    o.header().frame_id(params_.world_frame);
    o.child_frame_id(params_.body_frame);
    o.pose().position().x(s.position.x());
    o.pose().position().y(s.position.y());
    o.pose().position().z(s.position.z());
    o.pose().orientation().x(q.x());
    o.pose().orientation().y(q.y());
    o.pose().orientation().z(q.z());
    o.pose().orientation().w(q.w());
    o.twist().linear().x(v_body.x());
    o.twist().linear().y(v_body.y());
    o.twist().linear().z(v_body.z());
    o.twist().angular().x(w_body.x());
    o.twist().angular().y(w_body.y());
    o.twist().angular().z(w_body.z());
    truth_out_.publish(std::move(o));  // covariances stay 0: this is the truth
  }

  SimUavParams params_;
  WorldQueries queries_;
  UavModel model_;
  core::Output<msg::Odometry> truth_out_;
  core::Output<msg::Collision> collision_out_;
  core::StampedHistory<msg::VelocitySetpoint> setpoints_;
  core::MessagePtr<msg::VelocitySetpoint> applied_;
  std::optional<core::TimeNs> last_step_;
  std::string rejected_frame_;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/uav", flisp::sim::SimUav,
                         "simulated quadrotor: velocity setpoints in, ground truth and collisions out")

// sim/px4: the simulator's PX4 behind MAVLink on a UDP port, beside sim/uav.
// Frames from the companion (uav/mavlink_bridge) drive the offboard emulator
// (px4_offboard_emulator.h); its velocity command goes to sim/uav's setpoint
// input (a hold unless OFFBOARD and armed); sim/uav's ground truth becomes
// LOCAL_POSITION_NED and ATTITUDE. Everything runs on one timer of the
// component's clock, so simulated time works. docs/components/sim_px4.md.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "components/mavlink_bridge/mavlink_udp_link.h"
#include "components/sim_px4/px4_offboard_emulator.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/stamped_history.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/velocity.h"

namespace flisp::sim {

struct SimPx4Params {
  std::string bind_address = "127.0.0.1";
  uint32_t port = 14580;  // PX4 SITL's onboard link listens here
  std::string companion_address = "127.0.0.1";
  uint32_t companion_port = 14540;  // and sends to the companion here; 0: answers whoever spoke last
  uint32_t sysid = 1;
  uint32_t compid = 1;
  double rate_hz = 100.0;
  double heartbeat_period_s = 1.0;
  double telemetry_rate_hz = 50.0;
  double offboard_loss_timeout_s = 1.0;
  double stream_timeout_s = 0.5;
  bool armed_at_start = false;
  std::string world_frame = "world";

  void declare(core::ParameterDeclaration& d) {
    d.field("bind_address", bind_address, "IPv4 address the MAVLink socket binds").non_empty();
    d.field("port", port, "UDP port of the MAVLink socket; 0: any free port").range(0, 65535);
    d.field("companion_address", companion_address, "where MAVLink frames go (the companion's IPv4 address)").non_empty();
    d.field("companion_port", companion_port, "the companion's UDP port; 0: answer the source of the last datagram")
        .range(0, 65535);
    d.field("sysid", sysid, "the vehicle's MAVLink system id").range(1, 255);
    d.field("compid", compid, "the autopilot's MAVLink component id").range(1, 255);
    d.field("rate_hz", rate_hz, "socket reads, state machine steps and setpoints to sim/uav per second [Hz]")
        .range(20.0, 1000.0);
    d.field("heartbeat_period_s", heartbeat_period_s, "HEARTBEAT period [s]").range(0.1, 10.0);
    d.field("telemetry_rate_hz", telemetry_rate_hz, "LOCAL_POSITION_NED and ATTITUDE per second [Hz]").range(1.0, 250.0);
    d.field("offboard_loss_timeout_s", offboard_loss_timeout_s,
            "COM_OF_LOSS_T: no setpoint this long in OFFBOARD: AUTO LOITER [s]")
        .range(0.1, 60.0);
    d.field("stream_timeout_s", stream_timeout_s, "OFFBOARD is accepted only with a setpoint this recent [s]")
        .range(0.05, 10.0);
    d.field("armed_at_start", armed_at_start, "armed from the start (by the safety pilot), else only by COMPONENT_ARM_DISARM");
    d.field("frames.world", world_frame, "sim/uav's world frame: the setpoints' frame").non_empty();
  }
  std::string validate() const { return ""; }
};

namespace {

VehicleTruth truth_of(const msg::Odometry& o) {
  const auto& q = o.pose().orientation();
  const Eigen::Quaterniond rotation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  const Eigen::Vector3d v_body(o.twist().linear().x(), o.twist().linear().y(), o.twist().linear().z());
  const Eigen::Vector3d v_world = rotation * v_body;
  VehicleTruth t;
  t.position[0] = o.pose().position().x();
  t.position[1] = o.pose().position().y();
  t.position[2] = o.pose().position().z();
  for (int i = 0; i < 3; ++i) t.velocity[i] = v_world[i];
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d r = rotation.toRotationMatrix();
  t.yaw = std::atan2(r(1, 0), r(0, 0));
  t.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  t.roll = std::atan2(r(2, 1), r(2, 2));
  t.body_rates[0] = o.twist().angular().x();
  t.body_rates[1] = o.twist().angular().y();
  t.body_rates[2] = o.twist().angular().z();
  return t;
}

}  // namespace

class SimPx4 : public core::Component {
 public:
  explicit SimPx4(core::ComponentContext& context)
      : Component(context), params_(declare_parameters<SimPx4Params>()) {
    setpoint_out_ = declare_output<msg::VelocitySetpoint>("setpoint");
    const core::QoS truth_qos{core::Reliability::kReliable, core::Durability::kVolatile, 1, core::WhenBusy::kKeepLatest};
    declare_input<msg::Odometry>(
        "ground_truth", [this](const core::MessagePtr<msg::Odometry>& m) { truth_.add(m); }, truth_qos);
    declare_timer("step", 1.0 / params_.rate_hz, [this] { step(); });
  }

  // The socket is bound here, not at construction: `flisp check` and `flisp
  // component describe` construct components and must not take the port.
  void start() override {
    std::optional<mavlink::UdpPeer> companion;
    if (params_.companion_port != 0) companion = mavlink::UdpPeer{params_.companion_address, static_cast<uint16_t>(params_.companion_port)};
    link_ = std::make_unique<mavlink::UdpLink>(params_.bind_address, static_cast<uint16_t>(params_.port), companion,
                                               [this](const mavlink::Frame& f) {
                                                 if (px4_) px4_->handle(f, clock().now_seconds());
                                               });
    log().info(core::cat("MAVLink on udp ", params_.bind_address, ":", link_->local_port(), ", to ",
                         companion ? companion->address + ":" + std::to_string(companion->port) : "the last sender"));
  }
  void stop() override { link_.reset(); }

 private:
  void step() {
    const double now = clock().now_seconds();
    if (!px4_) {
      Px4EmulatorParams p;
      p.sysid = static_cast<uint8_t>(params_.sysid);
      p.compid = static_cast<uint8_t>(params_.compid);
      p.heartbeat_period_s = params_.heartbeat_period_s;
      p.telemetry_period_s = 1.0 / params_.telemetry_rate_hz;
      p.offboard_loss_timeout_s = params_.offboard_loss_timeout_s;
      p.stream_timeout_s = params_.stream_timeout_s;
      p.armed_at_start = params_.armed_at_start;
      px4_.emplace(p, now);  // boot at the first tick: a simulated clock starts at 0 before its first tick
    }
    link_->poll();
    if (const auto truth = truth_.latest_before(clock().now()); truth && truth != applied_truth_) {
      px4_->set_truth(truth_of(*truth));
      applied_truth_ = truth;
    }
    px4_->tick(now);
    for (const auto& datagram : px4_->take_outgoing()) link_->send(datagram);
    report_changes();
    publish_command();
  }

  void report_changes() {
    const std::string mode = std::string(px4_->armed() ? "armed" : "disarmed") + ", " + px4_->mode_name();
    if (mode != reported_mode_) {
      log().info("vehicle " + mode);
      reported_mode_ = mode;
    }
    if (px4_->last_refusal() != reported_refusal_) {
      reported_refusal_ = px4_->last_refusal();
      log().warn("setpoint refused: " + reported_refusal_);
    }
  }

  void publish_command() {
    const VelocityCommand c = px4_->command();
    msg::VelocitySetpoint s;
    s.header().stamp(core::to_msg_time(clock().now()));
    s.header().frame_id(params_.world_frame);
    s.linear().x(c.velocity_enu[0]);
    s.linear().y(c.velocity_enu[1]);
    s.linear().z(c.velocity_enu[2]);
    s.angular().z(c.yaw_rate);
    s.hold(c.hold);
    s.reason(c.reason);
    setpoint_out_.publish(std::move(s));
  }

  SimPx4Params params_;
  core::Output<msg::VelocitySetpoint> setpoint_out_;
  core::StampedHistory<msg::Odometry> truth_{8};
  core::MessagePtr<msg::Odometry> applied_truth_;
  std::unique_ptr<mavlink::UdpLink> link_;
  std::optional<Px4OffboardEmulator> px4_;
  std::string reported_mode_;
  std::string reported_refusal_;
};

}  // namespace flisp::sim

FLISP_REGISTER_COMPONENT("sim/px4", flisp::sim::SimPx4,
                         "simulated PX4 in offboard mode: MAVLink on UDP in, sim/uav setpoints out")

// The bridge's parts alone: the offboard sequencer against scripted vehicle
// answers, the safety gate's geometry, the limiter, the link monitor, and the
// NED/FRD -> ENU/FLU conversions against the frame change written out.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/link_monitor.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"
#include "components/mavlink_bridge/ned_to_enu.h"
#include "components/mavlink_bridge/offboard_sequencer.h"
#include "components/mavlink_bridge/safety_gate.h"
#include "components/mavlink_bridge/setpoint_limiter.h"

namespace flisp::mavlink_bridge::test {
namespace {

using mavlink::CommandAck;
using mavlink::Heartbeat;

Heartbeat vehicle_heartbeat(bool offboard, bool armed) {
  Heartbeat hb;
  hb.type = mavlink::kMavTypeQuadrotor;
  hb.autopilot = mavlink::kMavAutopilotPx4;
  hb.base_mode = mavlink::kModeFlagCustomModeEnabled | (armed ? mavlink::kModeFlagSafetyArmed : 0);
  hb.custom_mode = offboard ? 0x60000 : 0x3040000;
  return hb;
}

CommandAck ack(std::uint16_t command, std::uint8_t result) {
  CommandAck a;
  a.command = command;
  a.result = result;
  return a;
}

TEST_CASE("sequencer: TEMPORARILY_REJECTED waits and asks again, DENIED stops until asked", "[mavlink_bridge]") {
  SequencerParams params;
  OffboardSequencer s(params);
  CHECK(s.tick(0.0).empty());  // no vehicle: nothing to ask
  s.on_heartbeat(vehicle_heartbeat(false, false), 0.0);
  CHECK(s.phase() == OffboardPhase::kStreaming);
  CHECK(s.tick(0.5).empty());
  auto sent = s.tick(1.0);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].command == mavlink::kCmdDoSetMode);
  CHECK(sent[0].param2 == 6.0f);
  s.on_ack(ack(mavlink::kCmdDoSetMode, 1), 1.05);
  CHECK(s.phase() == OffboardPhase::kRetryWait);
  CHECK(s.phase_reason() == "DO_SET_MODE OFFBOARD TEMPORARILY_REJECTED");
  CHECK(s.tick(2.0).empty());
  CHECK(s.tick(3.1).size() == 1);  // retry_period_s 2
  s.on_ack(ack(mavlink::kCmdDoSetMode, 2), 3.15);
  CHECK(s.phase() == OffboardPhase::kLeftOffboard);
  CHECK(s.phase_reason() == "DO_SET_MODE OFFBOARD DENIED");
  CHECK(s.tick(10.0).empty());
  s.request_offboard();
  CHECK(s.tick(10.1).empty());  // streams again first
  CHECK(s.phase() == OffboardPhase::kStreaming);
  CHECK(s.tick(11.2).size() == 1);
}

TEST_CASE("sequencer: an unanswered command is sent again, then given up", "[mavlink_bridge]") {
  OffboardSequencer s(SequencerParams{});
  s.on_heartbeat(vehicle_heartbeat(false, false), 0.0);
  CHECK(s.tick(1.0).size() == 1);
  CHECK(s.tick(1.5).empty());
  const auto again = s.tick(2.0);
  REQUIRE(again.size() == 1);
  CHECK(again[0].confirmation == 1);
  CHECK(s.tick(3.0).size() == 1);
  CHECK(s.tick(4.0).empty());
  CHECK(s.phase() == OffboardPhase::kRetryWait);
  CHECK(s.phase_reason() == "DO_SET_MODE OFFBOARD: no COMMAND_ACK after 3 attempts");
}

TEST_CASE("sequencer: arming only on request, its outcome reported; ACCEPTED needs the HEARTBEAT", "[mavlink_bridge]") {
  OffboardSequencer s(SequencerParams{});
  s.request_arm(true);
  CHECK(s.tick(0.0).empty());  // kept until the vehicle is there
  s.on_heartbeat(vehicle_heartbeat(false, false), 0.1);
  const auto sent = s.tick(0.2);
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].command == mavlink::kCmdComponentArmDisarm);
  CHECK(sent[0].param1 == 1.0f);
  s.on_ack(ack(mavlink::kCmdComponentArmDisarm, 0), 0.25);
  CHECK(s.take_arm_outcome() == std::optional<std::string>("ARM ACCEPTED"));
  CHECK_FALSE(s.vehicle_armed());
  s.on_heartbeat(vehicle_heartbeat(false, true), 0.9);
  CHECK(s.vehicle_armed());
  // DO_SET_MODE ACCEPTED without the mode in the next HEARTBEATs: asked again.
  REQUIRE(s.tick(1.2).size() == 1);
  s.on_ack(ack(mavlink::kCmdDoSetMode, 0), 1.25);
  CHECK(s.phase() == OffboardPhase::kConfirming);
  s.tick(4.3);
  CHECK(s.phase() == OffboardPhase::kRetryWait);
}

SafetyInputs fresh_inputs(double t, const Eigen::Vector3d& uav, const Eigen::Vector3d& velocity) {
  SafetyInputs in;
  in.setpoint = SetpointInput{t, velocity, 0.0, false, ""};
  in.track = TrackInput{t, TrackState::kTracking, 0.05};
  PoseInput pose;
  pose.stamp_s = t;
  pose.position = uav;
  in.uav_pose = pose;
  in.ugv = UgvMotionInput{t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  in.path = PathInput{t, PathState::kPartial, "shortened"};
  return in;
}

TEST_CASE("gate: the sphere relative to a moving UGV, back towards the centre passes", "[mavlink_bridge]") {
  SafetyParams p;
  p.use_cloud = false;
  const SafetyGate gate(p);
  // UAV at the sphere's front edge, flying 1 m/s forward with the UGV driving 1 m/s: stays put relative to it.
  SafetyInputs in = fresh_inputs(10.0, {2.3, 0.0, 3.5}, {1.0, 0.0, 0.0});
  in.ugv->linear = {1.0, 0.0, 0.0};
  CHECK_FALSE(gate.evaluate(in, 10.0).hold);
  in.ugv->linear.setZero();  // the UGV stopped: the same setpoint leaves the sphere
  const SafetyDecision out = gate.evaluate(in, 10.0);
  CHECK(out.cause == HoldCause::kSphere);
  CHECK(out.reason == "setpoint would leave the communication sphere: 2.80 m from its centre in 0.50 s (radius 2.50 m, now 2.30 m)");
  // Outside already, heading back in: let through.
  in = fresh_inputs(10.0, {3.0, 0.0, 3.5}, {-0.5, 0.0, 0.0});
  CHECK_FALSE(gate.evaluate(in, 10.0).hold);
  // The UGV turning left at 1 rad/s: a UAV 2 m ahead falls behind to the right (ω × p = (0, 2, 0)).
  in = fresh_inputs(10.0, {2.0, 0.0, 3.5}, {0.0, 0.0, 0.0});
  in.ugv->angular = {0.0, 0.0, 1.0};
  CHECK(gate.predicted_position(*in.uav_pose, *in.ugv, {0, 0, 0}).isApprox(Eigen::Vector3d(2.0, -1.0, 3.5)));
  CHECK_FALSE(gate.evaluate(in, 10.0).hold);  // 2.24 m from the centre
  in.ugv->angular = {0.0, 0.0, 2.0};          // (2, -2): 2.83 m
  CHECK(gate.evaluate(in, 10.0).cause == HoldCause::kSphere);
  // The UAV's heading turns its body setpoint: facing left (yaw 90°), forward is +y.
  in = fresh_inputs(10.0, {0.0, 0.0, 3.5}, {1.0, 0.0, 0.0});
  in.uav_pose->orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  CHECK(gate.predicted_position(*in.uav_pose, *in.ugv, {1, 0, 0}).isApprox(Eigen::Vector3d(0.0, 0.5, 3.5)));
}

TEST_CASE("gate: bounds, track and path states, stale inputs", "[mavlink_bridge]") {
  SafetyParams p;
  p.use_cloud = false;
  p.sphere_radius_m = 100.0;
  const SafetyGate gate(p);
  SafetyInputs in = fresh_inputs(10.0, {0.0, 0.0, 0.7}, {0.0, 0.0, -1.0});
  SafetyDecision out = gate.evaluate(in, 10.0);
  CHECK(out.cause == HoldCause::kBounds);
  CHECK(out.reason == "setpoint would leave the bounds by 0.30 m in 0.50 s at (0.00, 0.00, 0.20)");
  in.setpoint->velocity = {0.0, 0.0, 1.0};
  CHECK_FALSE(gate.evaluate(in, 10.0).hold);
  CHECK(gate.evaluate(in, 10.26).reason == "setpoint stale (0.26 s old, timeout 0.25 s)");
  in.track->time_since_measurement_s = 0.4;
  CHECK(gate.evaluate(in, 10.0).reason == "track: 0.40 s since the last measurement (max 0.30 s)");
  in.track->state = TrackState::kSearching;
  CHECK(gate.evaluate(in, 10.0).reason == "track SEARCHING (0.40 s since the last measurement)");
  in = fresh_inputs(10.0, {0.0, 0.0, 3.0}, {0.0, 0.0, 0.0});
  in.setpoint->hold = true;
  in.setpoint->reason = "path: BLOCKED: gate";
  CHECK(gate.evaluate(in, 10.0).reason == "follower holds: path: BLOCKED: gate");
  in = fresh_inputs(10.0, {0.0, 0.0, 3.0}, {0.0, 0.0, 0.0});
  in.path.reset();
  CHECK(gate.evaluate(in, 10.0).reason == "no UAV path received");
  in.path = PathInput{10.0, PathState::kInvalid, ""};
  CHECK(gate.evaluate(in, 10.0).reason == "UAV path INVALID");
  // Without a tracker state (use_track false) the pose still has to be fresh.
  in = fresh_inputs(10.0, {0.0, 0.0, 3.0}, {0.0, 0.0, 0.0});
  in.track.reset();
  CHECK(gate.evaluate(in, 10.0).reason == "no track received");
  SafetyParams no_track = p;
  no_track.use_track = false;
  CHECK_FALSE(SafetyGate(no_track).evaluate(in, 10.0).hold);
  in.setpoint->stamp_s = 10.3;
  CHECK(SafetyGate(no_track).evaluate(in, 10.31).reason.find("UAV pose stale") == 0);
  p.use_cloud = true;
  in = fresh_inputs(10.0, {0.0, 0.0, 3.0}, {0.0, 0.0, 0.0});
  CHECK(SafetyGate(p).evaluate(in, 10.0).reason == "no cloud received");
}

TEST_CASE("gate: a cloud point near the path of the setpoint, with the UGV's motion since the scan", "[mavlink_bridge]") {
  SafetyParams p;
  p.clearance_m = 0.5;
  const SafetyGate gate(p);
  CloudInput cloud;
  cloud.stamp_s = 9.9;
  cloud.points = {{1.0f, 0.0f, 3.5f}};  // 1 m ahead of the UAV at the scan
  SafetyInputs in = fresh_inputs(10.0, {0.0, 0.0, 3.5}, {0.8, 0.0, 0.0});
  in.cloud = &cloud;
  SafetyDecision out = gate.evaluate(in, 10.0);  // 0.4 m ahead in 0.5 s: 0.6 m from the point
  CHECK_FALSE(out.hold);
  // The UGV drove 1 m/s since the scan (0.1 s): the point is 0.1 m nearer now.
  in.ugv->linear = {1.0, 0.0, 0.0};
  in.setpoint->velocity = {2.0, 0.0, 0.0};  // 1 m/s relative to the UGV: from 0.9 m to 0.4 m from the point
  out = gate.evaluate(in, 10.0);
  CHECK(out.cause == HoldCause::kWall);
  CHECK(out.reason == "setpoint would pass 0.40 m from the tunnel (clearance 0.50 m, now 0.90 m)");
}

TEST_CASE("limiter: speed, climb, descent, yaw rate, then the acceleration from the last command", "[mavlink_bridge]") {
  LimitParams p;
  SetpointLimiter limiter(p);
  limiter.hold(0.0);
  LimitedSetpoint out = limiter.limit({3.0, 4.0, -2.0}, 2.0, 0.05);
  CHECK(out.speed_limited);
  CHECK(out.accel_limited);
  CHECK(std::hypot(out.velocity.x(), out.velocity.y()) == Approx(1.5 * 0.05));
  CHECK(out.velocity.z() == Approx(-1.0 * 0.05));
  CHECK(out.yaw_rate == Approx(0.8));
  for (int i = 2; i < 200; ++i) out = limiter.limit({3.0, 4.0, -2.0}, 0.1, 0.05 * i);
  CHECK(out.velocity.x() == Approx(2.0 * 0.6));
  CHECK(out.velocity.y() == Approx(2.0 * 0.8));
  CHECK(out.velocity.z() == Approx(-1.0));
  CHECK_FALSE(out.accel_limited);
  out = limiter.limit({0.5, 0.0, 0.0}, 0.0, 10.0);
  CHECK_FALSE(out.speed_limited);
}

TEST_CASE("link monitor: up with the first HEARTBEAT, lost after the timeout, once", "[mavlink_bridge]") {
  LinkMonitor link(3.0);
  CHECK_FALSE(link.update(100.0));
  CHECK(link.heartbeat_age_s(100.0) == -1.0);
  link.on_heartbeat(101.0);
  CHECK(link.take_change() == std::optional<std::string>("vehicle link up"));
  CHECK_FALSE(link.update(104.0));
  CHECK(link.update(104.01));
  CHECK_FALSE(link.alive());
  CHECK(link.take_change() == std::optional<std::string>("vehicle link lost: no HEARTBEAT for 3.01 s (timeout 3.00 s)"));
  CHECK_FALSE(link.update(110.0));
  CHECK_FALSE(link.take_change());
}

TEST_CASE("NED/FRD telemetry in ENU/FLU, against the frame change T R F written out", "[mavlink_bridge]") {
  mavlink::LocalPositionNed p;
  p.x = 1;
  p.y = 2;
  p.z = -3;
  p.vx = 0.1f;
  p.vy = 0.2f;
  p.vz = 0.3f;
  CHECK(position_enu(p).isApprox(Eigen::Vector3d(2, 1, 3)));
  CHECK(velocity_enu(p).isApprox(Eigen::Vector3d(0.2, 0.1, -0.3), 1e-6));
  mavlink::Attitude a;
  a.roll = 0.2f;
  a.pitch = -0.3f;
  a.yaw = 1.1f;
  a.rollspeed = 0.01f;
  a.pitchspeed = 0.02f;
  a.yawspeed = 0.03f;
  const Eigen::Matrix3d ned_from_frd = (Eigen::AngleAxisd(a.yaw, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(a.pitch, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(a.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d frd_from_flu = Eigen::Vector3d(1, -1, -1).asDiagonal();
  CHECK(orientation_enu(a).toRotationMatrix().isApprox(enu_from_ned * ned_from_frd * frd_from_flu, 1e-6));
  CHECK(body_rates_flu(a).isApprox(frd_from_flu * Eigen::Vector3d(0.01, 0.02, 0.03), 1e-6));
}

}  // namespace
}  // namespace flisp::mavlink_bridge::test

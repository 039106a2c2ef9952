// The bridge and the simulated PX4 in one process, over real UDP on
// 127.0.0.1 (both sockets on ephemeral ports), on a manual clock: each step
// advances time, lets each side send what is due and read what arrived. The
// vehicle is a point that flies the emulator's velocity command exactly.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "components/mavlink_bridge/mavlink_bridge.h"
#include "components/mavlink_bridge/mavlink_udp_link.h"
#include "components/sim_px4/px4_offboard_emulator.h"

namespace flisp::mavlink_bridge::test {

struct Px4Loop {
  double t = 100.0;  // any epoch
  sim::Px4OffboardEmulator px4;
  MavlinkBridge bridge;
  std::unique_ptr<mavlink::UdpLink> px4_link;
  std::unique_ptr<mavlink::UdpLink> bridge_link;
  sim::VehicleTruth truth;
  bool px4_running = true;        // false: the vehicle is silent (and deaf)
  bool bridge_streaming = true;   // false: the bridge sends nothing at all
  double stream_period_s = 0.05;  // 20 Hz
  double next_stream_s = 0, next_heartbeat_s = 0;
  std::vector<BridgeEvent> events;
  // The follower's setpoint (FLU) sent on each bridge tick, stamped now; the
  // safety inputs are refreshed each step unless the test stops them.
  Eigen::Vector3d follower_velocity = Eigen::Vector3d::Zero();
  bool fresh_track = true, fresh_pose = true, fresh_path = true, fresh_ugv = true;
  TrackState track_state = TrackState::kTracking;

  static BridgeParams default_params() {
    BridgeParams p;
    p.safety.use_cloud = false;
    return p;
  }

  explicit Px4Loop(BridgeParams params = default_params(), sim::Px4EmulatorParams px4_params = {})
      : px4(px4_params, t), bridge(params, t) {
    px4_link = std::make_unique<mavlink::UdpLink>("127.0.0.1", 0, std::nullopt, [this](const mavlink::Frame& f) {
      px4.handle(f, t);
    });
    bridge_link = std::make_unique<mavlink::UdpLink>("127.0.0.1", 0, mavlink::UdpPeer{"127.0.0.1", px4_link->local_port()},
                                                    [this](const mavlink::Frame& f) { bridge.handle(f, t); });
    truth.position[2] = 3.5;  // at the sphere's centre above a UGV standing at the world origin
    px4.set_truth(truth);
    next_stream_s = next_heartbeat_s = t;
  }

  // The UAV relative to the UGV (which stands still at the origin, level).
  void refresh_inputs() {
    SafetyInputs& in = bridge.inputs();
    in.setpoint = SetpointInput{t, follower_velocity, 0.0, false, ""};
    if (fresh_track) in.track = TrackInput{t, track_state, 0.0};
    if (fresh_pose) {
      PoseInput pose;
      pose.stamp_s = t;
      pose.position = {truth.position[0], truth.position[1], truth.position[2]};
      pose.orientation = Eigen::AngleAxisd(truth.yaw, Eigen::Vector3d::UnitZ());
      in.uav_pose = pose;
    }
    if (fresh_ugv) in.ugv = UgvMotionInput{t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    if (fresh_path) in.path = PathInput{t, PathState::kValid, ""};
  }

  // The bridge talks first, so the emulator (which answers whoever spoke to
  // it last) knows where to send from the first step on.
  void step(double dt = 0.01) {
    t += dt;
    refresh_inputs();
    if (bridge_streaming) {
      if (t >= next_heartbeat_s) {
        bridge_link->send(bridge.heartbeat());
        next_heartbeat_s += 1.0;
      }
      if (t >= next_stream_s) {
        for (const auto& datagram : bridge.stream(t)) bridge_link->send(datagram);
        next_stream_s += stream_period_s;
      }
    } else {
      bridge.update_link(t);
    }
    // Loopback UDP is queued at the receiver during sendto: read in the same step.
    if (px4_running) {
      px4_link->poll();
      const sim::VelocityCommand c = px4.command();
      for (int i = 0; i < 3; ++i) {
        truth.velocity[i] = c.hold ? 0.0 : c.velocity_enu[i];
        truth.position[i] += truth.velocity[i] * dt;
      }
      truth.yaw += (c.hold ? 0.0 : c.yaw_rate) * dt;
      truth.body_rates[2] = c.hold ? 0.0 : c.yaw_rate;
      px4.set_truth(truth);
      px4.tick(t);
      for (const auto& datagram : px4.take_outgoing()) px4_link->send(datagram);
    }
    bridge_link->poll();
    for (auto& e : bridge.take_events()) events.push_back(std::move(e));
  }

  void run(double seconds) {
    const double end = t + seconds;
    while (t < end - 1e-9) step();
  }
  /// Steps until `done()` or `limit_s` passed; returns the time it took (limit_s + 1 if never).
  double run_until(const std::function<bool()>& done, double limit_s) {
    const double begin = t;
    while (t - begin < limit_s) {
      step();
      if (done()) return t - begin;
    }
    return limit_s + 1.0;
  }
  /// Entry into OFFBOARD and, with an operator's ARM, armed.
  void reach_offboard_armed() {
    run_until([this] { return bridge.sequencer().phase() == OffboardPhase::kOffboard; }, 5.0);
    bridge.operator_order(OperatorOrder::kArm, "test");
    run_until([this] { return px4.armed() && bridge.sequencer().vehicle_armed(); }, 5.0);
  }
  std::size_t events_containing(const std::string& text) const {
    std::size_t n = 0;
    for (const auto& e : events) n += e.text.find(text) != std::string::npos;
    return n;
  }
  double speed() const { return std::sqrt(truth.velocity[0] * truth.velocity[0] + truth.velocity[1] * truth.velocity[1] +
                                          truth.velocity[2] * truth.velocity[2]); }
};

}  // namespace flisp::mavlink_bridge::test

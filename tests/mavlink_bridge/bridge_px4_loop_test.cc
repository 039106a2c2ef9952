// uav/mavlink_bridge's library against the simulated PX4 (components/sim_px4)
// over real UDP on 127.0.0.1, on a manual clock (px4_loop.h): the offboard
// entry, arming only by an operator, ACKs, COM_OF_LOSS_T, each safety hold
// within 0.5 s with its reason, the limits, link loss.
#include <catch2/catch.hpp>

#include "components/mavlink/mavlink_px4.h"
#include "tests/mavlink_bridge/px4_loop.h"

namespace flisp::mavlink_bridge::test {
namespace {

TEST_CASE("the entry sequence streams first, then reaches OFFBOARD through ACK and HEARTBEAT", "[mavlink_bridge]") {
  Px4Loop loop;
  loop.run(0.5);
  // Vehicle heard, setpoints streaming, no mode request yet (pre_stream_s 1 s).
  CHECK(loop.bridge.link().alive());
  CHECK(loop.bridge.sequencer().phase() == OffboardPhase::kStreaming);
  CHECK(loop.px4.counters().setpoints_used >= 9);
  CHECK(loop.px4.counters().commands == 0);
  CHECK_FALSE(loop.px4.offboard());
  const double took = loop.run_until([&] { return loop.bridge.sequencer().phase() == OffboardPhase::kOffboard; }, 5.0);
  CHECK(took < 2.0);  // 1 s of stream, then the ACK, then the next HEARTBEAT (1 Hz)
  CHECK(loop.px4.offboard());
  CHECK(loop.px4.counters().commands == 1);
  REQUIRE(loop.bridge.vehicle().ack);
  CHECK(loop.bridge.vehicle().ack->command == mavlink::kCmdDoSetMode);
  CHECK(loop.bridge.vehicle().ack->result == 0);
  CHECK(mavlink::is_offboard(*loop.bridge.vehicle().heartbeat));
  CHECK(loop.events_containing("COMMAND_ACK DO_SET_MODE (176): ACCEPTED") == 1);
  CHECK(loop.events_containing("offboard phase OFFBOARD") == 1);
  // The bridge's own HEARTBEAT reached the vehicle as an onboard controller's.
  CHECK(loop.px4.counters().companion_heartbeats >= 1);
}

TEST_CASE("the bridge never arms by itself; an operator's ARM arms and the UAV flies the setpoint", "[mavlink_bridge]") {
  Px4Loop loop;
  loop.follower_velocity = {0.5, 0.0, 0.0};
  loop.run(6.0);
  CHECK(loop.px4.offboard());
  CHECK_FALSE(loop.px4.armed());
  CHECK_FALSE(loop.bridge.sequencer().vehicle_armed());
  CHECK(loop.px4.counters().commands == 1);  // DO_SET_MODE only, no COMPONENT_ARM_DISARM
  CHECK(loop.px4.command().hold);
  CHECK(loop.px4.command().reason == "not armed");
  CHECK(loop.truth.position[0] == Approx(0.0).margin(1e-9));  // has not moved

  loop.bridge.operator_order(OperatorOrder::kArm, "test pilot");
  const double took = loop.run_until([&] { return loop.bridge.sequencer().vehicle_armed(); }, 3.0);
  CHECK(took <= 1.1);  // the ACK at once, the armed flag with the next HEARTBEAT
  CHECK(loop.px4.armed());
  CHECK(loop.bridge.vehicle().ack->command == mavlink::kCmdComponentArmDisarm);
  CHECK(loop.events_containing("ARM ACCEPTED") == 1);
  const double x0 = loop.truth.position[0];
  loop.run(2.0);
  // Yaw 0: FLU forward is ENU east, 0.5 m/s for 2 s.
  CHECK(loop.truth.position[0] - x0 == Approx(1.0).margin(0.02));
  CHECK(loop.truth.position[1] == Approx(0.0).margin(1e-6));
  CHECK(loop.truth.position[2] == Approx(3.5).margin(1e-6));
  // LOCAL_POSITION_NED came back: north = y_enu, east = x_enu.
  REQUIRE(loop.bridge.vehicle().position);
  CHECK(loop.bridge.vehicle().position->y == Approx(loop.truth.position[0]).margin(0.05));
  CHECK(loop.bridge.vehicle().position->x == Approx(0.0).margin(1e-4));
}

TEST_CASE("body setpoints turn with the heading: FLU forward and left at yaw 90 degrees", "[mavlink_bridge]") {
  Px4Loop loop;
  loop.truth.yaw = 1.5707963267948966;  // facing north
  loop.reach_offboard_armed();
  loop.follower_velocity = {0.5, 0.5, 0.2};  // forward (north), left (west), up
  loop.run(3.0);
  CHECK(loop.truth.velocity[1] == Approx(0.5).margin(1e-3));   // north
  CHECK(loop.truth.velocity[0] == Approx(-0.5).margin(1e-3));  // west
  CHECK(loop.truth.velocity[2] == Approx(0.2).margin(1e-3));   // up
}

TEST_CASE("PX4 leaves OFFBOARD 1 s after the last setpoint; the bridge reports it", "[mavlink_bridge]") {
  Px4Loop loop;
  loop.reach_offboard_armed();
  REQUIRE(loop.px4.offboard());
  loop.bridge_streaming = false;
  const double left = loop.run_until([&] { return !loop.px4.offboard(); }, 3.0);
  CHECK(left >= 0.95);
  CHECK(left <= 1.1);
  CHECK(loop.px4.mode_name() == "AUTO LOITER");
  CHECK(loop.px4.counters().offboard_losses == 1);
  CHECK(loop.px4.command().hold);
  // The bridge hears it in the next HEARTBEAT.
  loop.run(1.1);
  CHECK(loop.bridge.sequencer().phase() == OffboardPhase::kLeftOffboard);
  CHECK(loop.bridge.sequencer().phase_reason().find("vehicle left OFFBOARD for custom_mode 0x3040000") != std::string::npos);
  // It does not fight the failsafe: streaming again brings no new request until an operator asks.
  loop.bridge_streaming = true;
  loop.run(3.0);
  CHECK_FALSE(loop.px4.offboard());
  loop.bridge.operator_order(OperatorOrder::kEnterOffboard, "pilot agrees");
  CHECK(loop.run_until([&] { return loop.px4.offboard(); }, 3.0) < 2.0);
}

struct HoldCase {
  const char* name;
  std::function<void(Px4Loop&)> inject;
  const char* reason;
  double stale_after_s = 0.0;  // a stream that stops is stale only after its timeout
};

TEST_CASE("each safety reason holds the UAV within 0.5 s, logged once", "[mavlink_bridge]") {
  const std::vector<HoldCase> cases = {
      {"track stale", [](Px4Loop& l) { l.fresh_track = false; }, "track stale", 0.3},
      {"track LOST", [](Px4Loop& l) { l.track_state = TrackState::kLost; }, "track LOST"},
      {"track COASTING", [](Px4Loop& l) { l.track_state = TrackState::kCoasting; }, "track COASTING"},
      {"UAV pose stale", [](Px4Loop& l) { l.fresh_pose = false; }, "UAV pose stale", 0.3},
      {"UGV odometry stale", [](Px4Loop& l) { l.fresh_ugv = false; }, "UGV odometry stale", 0.3},
      {"path stale", [](Px4Loop& l) { l.fresh_path = false; }, "UAV path stale", 1.0},
      {"path blocked", [](Px4Loop& l) { l.fresh_path = false; l.bridge.inputs().path = PathInput{l.t, PathState::kBlocked, "gate"}; },
       "UAV path BLOCKED: gate"},
      {"operator hold", [](Px4Loop& l) { l.bridge.operator_order(OperatorOrder::kHold, "pause for a photo"); },
       "operator hold: pause for a photo"},
      // drifted to 2.2 m from the sphere's centre, then 1 m/s further out: 2.7 m in 0.5 s
      {"sphere", [](Px4Loop& l) { l.truth.position[0] = 2.2; l.follower_velocity = {1.0, 0.0, 0.0}; },
       "setpoint would leave the communication sphere"},
  };
  for (const HoldCase& c : cases) {
    DYNAMIC_SECTION(c.name) {
      Px4Loop loop;
      loop.reach_offboard_armed();
      loop.follower_velocity = {0.3, 0.0, 0.0};
      loop.run(1.0);
      REQUIRE_FALSE(loop.bridge.decision().hold);
      REQUIRE(loop.speed() == Approx(0.3).margin(1e-3));
      c.inject(loop);
      const double took = loop.run_until([&] { return loop.speed() == 0.0; }, 2.0);
      INFO(loop.bridge.decision().reason);
      // From the moment the input is stale (or wrong) to zero velocity at the vehicle.
      CHECK(took >= c.stale_after_s);
      CHECK(took <= c.stale_after_s + 0.5);
      CHECK(loop.bridge.decision().hold);
      CHECK(loop.bridge.decision().reason.find(c.reason) != std::string::npos);
      CHECK(loop.px4.offboard());  // zero velocity streamed: still in OFFBOARD
      loop.run(2.0);               // 40 holds streamed, one log line
      CHECK(loop.speed() == 0.0);
      CHECK(loop.events_containing(std::string("hold: ") + c.reason) == 1);
    }
  }
}

TEST_CASE("a setpoint towards a wall point of the cloud holds; moving away passes", "[mavlink_bridge]") {
  BridgeParams params = Px4Loop::default_params();
  params.safety.use_cloud = true;
  params.safety.clearance_m = 0.5;
  Px4Loop loop(params);
  CloudInput cloud;
  // A wall 1 m to the UAV's left (y = +1 in base_link), 5 m of it.
  for (double x = -2.0; x <= 2.0; x += 0.1) {
    for (double z = 2.5; z <= 4.5; z += 0.1) cloud.points.emplace_back(float(x), 1.0f, float(z));
  }
  loop.reach_offboard_armed();
  loop.follower_velocity = {0.0, 1.2, 0.0};  // left, at the wall: 0.6 m in 0.5 s, inside the clearance
  const auto refresh_cloud = [&] {
    cloud.stamp_s = loop.t;
    loop.bridge.inputs().cloud = &cloud;
  };
  refresh_cloud();
  const double took = loop.run_until([&] { refresh_cloud(); return loop.bridge.decision().cause == HoldCause::kWall; }, 2.0);
  CHECK(took <= 0.1);
  CHECK(loop.bridge.decision().cause == HoldCause::kWall);
  CHECK(loop.bridge.decision().reason.find("from the tunnel (clearance 0.50 m") != std::string::npos);
  CHECK(loop.truth.position[1] < 0.1);
  // Drifted to 0.3 m from the wall: moving away is the way out and passes.
  loop.truth.position[1] = 0.7;
  loop.follower_velocity = {0.0, -0.5, 0.0};
  for (int i = 0; i < 50; ++i) {
    refresh_cloud();
    loop.step();
  }
  CHECK_FALSE(loop.bridge.decision().hold);
  CHECK(loop.truth.velocity[0] == Approx(0.0).margin(1e-6));
  CHECK(loop.truth.velocity[1] == Approx(-0.5).margin(1e-3));
  // Without a fresh cloud it holds.
  loop.run(1.0);
  CHECK(loop.bridge.decision().reason.find("cloud stale") != std::string::npos);
}

TEST_CASE("speed and acceleration limits from the parameters reach the vehicle", "[mavlink_bridge]") {
  BridgeParams params = Px4Loop::default_params();
  params.limits.max_horizontal_speed_mps = 0.8;
  params.limits.max_horizontal_accel_mps2 = 0.5;
  params.safety.sphere_radius_m = 50.0;  // room to fly
  params.safety.bounds_min = {-100, -100, -100};
  params.safety.bounds_max = {100, 100, 100};
  Px4Loop loop(params);
  loop.reach_offboard_armed();
  loop.follower_velocity = {3.0, 0.0, 0.0};
  double largest_step = 0.0, previous = 0.0;
  for (int i = 0; i < 300; ++i) {
    loop.step();
    largest_step = std::max(largest_step, loop.speed() - previous);
    previous = loop.speed();
  }
  CHECK(loop.speed() == Approx(0.8).margin(1e-4));
  CHECK(largest_step <= 0.5 * 0.05 + 1e-4);  // one 20 Hz tick at 0.5 m/s²
  CHECK(loop.bridge.counters().speed_limited > 50);
  CHECK(loop.bridge.counters().accel_limited >= 30);  // 1.6 s of ramp
  CHECK(loop.events_containing("setpoints cut to the speed limits") == 1);
}

TEST_CASE("vehicle link loss is detected when the vehicle's HEARTBEATs stop", "[mavlink_bridge]") {
  BridgeParams params = Px4Loop::default_params();
  params.link_timeout_s = 2.5;
  Px4Loop loop(params);
  loop.reach_offboard_armed();
  REQUIRE(loop.bridge.link().alive());
  loop.px4_running = false;
  const double lost = loop.run_until([&] { return !loop.bridge.link().alive(); }, 6.0);
  // The last HEARTBEAT came up to 1 s before the vehicle stopped.
  CHECK(lost >= 1.5);
  CHECK(lost <= 2.6);
  CHECK(loop.bridge.sequencer().phase() == OffboardPhase::kNoVehicle);
  CHECK(loop.events_containing("vehicle link lost: no HEARTBEAT for 2.5") == 1);
  // The vehicle talks again: the link is up again, said once more.
  loop.px4_running = true;
  loop.run(3.0);
  CHECK(loop.bridge.link().alive());
  CHECK(loop.events_containing("vehicle link up") == 2);
}

}  // namespace
}  // namespace flisp::mavlink_bridge::test

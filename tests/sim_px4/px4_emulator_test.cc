// The simulated PX4's offboard state machine alone (components/sim_px4):
// frames in through the real parser, frames out decoded again.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/mavlink_mode_flags.h"
#include "components/sim_px4/px4_offboard_emulator.h"

namespace flisp::sim::test {
namespace {

using namespace flisp::mavlink;

struct Bench {
  explicit Bench(const Px4EmulatorParams& params = {}) : px4(params, 0.0) {}
  Px4OffboardEmulator px4;
  Sender companion{1, 191, 0};
  std::vector<Frame> out;

  void send(const std::vector<std::uint8_t>& bytes, double t) {
    Parser parser([&](const Frame& f) { px4.handle(f, t); });
    parser.feed(bytes);
    parser.finish();
  }
  void tick(double t) {
    px4.tick(t);
    Parser parser([&](const Frame& f) { out.push_back(f); });
    for (const auto& d : px4.take_outgoing()) {
      parser.feed(d);
      parser.finish();
    }
  }
  template <typename M>
  std::vector<M> received() const {
    std::vector<M> all;
    for (const Frame& f : out) {
      if (auto m = decode_as<M>(f)) all.push_back(*m);
    }
    return all;
  }
  void setpoint(double t, float vx = 1, float vy = 0, float vz = 0, std::uint8_t frame = kMavFrameLocalNed) {
    SetPositionTargetLocalNed s = velocity_setpoint_ned({vy, vx, -vz, 0.f}, 0, 1, 1);
    s.coordinate_frame = frame;
    send(encode_message(companion, s), t);
  }
};

TEST_CASE("PX4 emulator: HEARTBEAT at 1 Hz with custom_mode and the armed flag; ACKs of 176 and 400", "[sim_px4]") {
  Bench b;
  for (int i = 0; i <= 300; ++i) b.tick(i * 0.01);
  auto hbs = b.received<Heartbeat>();
  REQUIRE(hbs.size() == 4);  // t = 0, 1, 2, 3
  CHECK(hbs[0].type == kMavTypeQuadrotor);
  CHECK(hbs[0].autopilot == kMavAutopilotPx4);
  CHECK(hbs[0].custom_mode == px4_custom_mode({4, 3}));  // AUTO LOITER
  CHECK((hbs[0].base_mode & kModeFlagCustomModeEnabled) != 0);
  CHECK((hbs[0].base_mode & kModeFlagSafetyArmed) == 0);
  CHECK(b.out.front().sysid == 1);
  CHECK(b.out.front().compid == 1);

  // OFFBOARD without a stream: refused, as PX4 does.
  b.send(encode_message(b.companion, set_offboard_mode_command(1, 1)), 3.0);
  b.tick(3.0);
  auto acks = b.received<CommandAck>();
  REQUIRE(acks.size() == 1);
  CHECK(acks[0].command == kCmdDoSetMode);
  CHECK(acks[0].result == 1);  // TEMPORARILY_REJECTED
  CHECK(acks[0].target_system == 1);
  CHECK(acks[0].target_component == 191);
  // Streaming: accepted.
  for (int i = 0; i < 10; ++i) b.setpoint(3.0 + 0.05 * i);
  b.send(encode_message(b.companion, set_offboard_mode_command(1, 1)), 3.5);
  b.send(encode_message(b.companion, arm_command(1, 1, true)), 3.5);
  b.send(encode_message(b.companion, arm_command(1, 1, true)), 3.5);  // already armed: DENIED
  b.send(encode_message(b.companion, set_message_interval_command(1, 1, 32, 1e4f)), 3.5);
  b.tick(3.5);
  acks = b.received<CommandAck>();
  REQUIRE(acks.size() == 5);
  CHECK(acks[1].result == 0);
  CHECK(acks[2].command == kCmdComponentArmDisarm);
  CHECK(acks[2].result == 0);
  CHECK(acks[3].result == 2);
  CHECK(acks[4].result == 3);  // UNSUPPORTED
  CHECK(b.px4.offboard());
  CHECK(b.px4.armed());
  b.tick(4.0);
  hbs = b.received<Heartbeat>();
  CHECK(hbs.back().custom_mode == 0x60000);
  CHECK(is_offboard(hbs.back()));
  CHECK((hbs.back().base_mode & kModeFlagSafetyArmed) != 0);
  CHECK(hbs.back().system_status == kMavStateActive);
  // Commands for another vehicle are not ours.
  b.send(encode_message(b.companion, arm_command(7, 1, false)), 4.0);
  CHECK(b.px4.armed());
  CHECK(b.px4.counters().not_for_us == 1);
}

TEST_CASE("PX4 emulator: the newest setpoint is the command in OFFBOARD and armed; 1 s of silence: AUTO LOITER",
          "[sim_px4]") {
  Px4EmulatorParams params;
  params.armed_at_start = true;
  Bench b(params);
  VehicleTruth truth;
  truth.yaw = 0.0;  // facing east
  b.px4.set_truth(truth);
  b.setpoint(0.0, 1.0, 2.0, -0.5);  // NED: north 1, east 2, up 0.5
  CHECK(b.px4.command().hold);
  CHECK(b.px4.command().reason == "mode AUTO LOITER");
  b.send(encode_message(b.companion, set_offboard_mode_command(1, 1)), 0.1);
  VelocityCommand c = b.px4.command();
  REQUIRE_FALSE(c.hold);
  CHECK(c.velocity_enu[0] == 2.0);
  CHECK(c.velocity_enu[1] == 1.0);
  CHECK(c.velocity_enu[2] == 0.5);
  // BODY_NED: turned by the heading (east): body forward 1 is east, body right 2 is south.
  b.setpoint(0.5, 1.0, 2.0, 0.0, kMavFrameBodyNed);
  c = b.px4.command();
  CHECK(c.velocity_enu[0] == Approx(1.0));
  CHECK(c.velocity_enu[1] == Approx(-2.0));
  // Refused setpoints: counted, the last command stays.
  SetPositionTargetLocalNed bad = velocity_setpoint_ned({1, 1, 1, 0}, 0, 1, 1);
  bad.coordinate_frame = 7;
  b.send(encode_message(b.companion, bad), 0.6);
  bad.coordinate_frame = kMavFrameLocalNed;
  bad.type_mask = 0;  // position too
  b.send(encode_message(b.companion, bad), 0.6);
  bad.type_mask = kTypeMaskVelocityYawRate;
  bad.vx = NAN;
  b.send(encode_message(b.companion, bad), 0.6);
  CHECK(b.px4.counters().setpoints_refused == 3);
  CHECK(b.px4.last_refusal() == "non-finite velocity, yaw or yaw rate");
  CHECK(b.px4.command().velocity_enu[0] == Approx(1.0));
  b.tick(1.5);
  CHECK(b.px4.offboard());  // 1.0 s since 0.5
  b.tick(1.51);
  CHECK_FALSE(b.px4.offboard());
  CHECK(b.px4.mode_name() == "AUTO LOITER");
  CHECK(b.px4.command().hold);
  CHECK(b.px4.counters().offboard_losses == 1);
}

TEST_CASE("PX4 emulator: LOCAL_POSITION_NED from the start pose and ATTITUDE at 50 Hz", "[sim_px4]") {
  Bench b;
  VehicleTruth truth;
  truth.position[0] = 10;
  truth.position[1] = 20;
  truth.position[2] = 3;
  b.px4.set_truth(truth);
  truth.position[0] = 11;  // 1 m east of the start
  truth.position[2] = 5;   // 2 m up
  truth.velocity[1] = 0.5;  // north
  truth.yaw = 0.0;          // east: NED yaw pi/2
  truth.pitch = 0.1;        // FLU nose down
  truth.body_rates[2] = 0.2;
  b.px4.set_truth(truth);
  for (int i = 0; i < 100; ++i) b.tick(i * 0.01);
  const auto positions = b.received<LocalPositionNed>();
  const auto attitudes = b.received<Attitude>();
  CHECK(positions.size() == 50);
  CHECK(attitudes.size() == 50);
  CHECK(positions.back().x == Approx(0.0));
  CHECK(positions.back().y == Approx(1.0));
  CHECK(positions.back().z == Approx(-2.0));
  CHECK(positions.back().vx == Approx(0.5));
  CHECK(positions.back().time_boot_ms >= 980);  // the last of the 50 Hz grid within the second
  CHECK(positions.back().time_boot_ms <= 990);
  CHECK(attitudes.back().yaw == Approx(M_PI / 2));
  CHECK(attitudes.back().pitch == Approx(-0.1));
  CHECK(attitudes.back().yawspeed == Approx(-0.2));
}

}  // namespace
}  // namespace flisp::sim::test

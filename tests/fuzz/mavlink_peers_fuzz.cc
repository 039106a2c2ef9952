// Fuzz target for the two ends of the UAV's MAVLink link that act on bytes
// from the network: the simulated PX4 (components/sim_px4, it reads the
// companion's commands and setpoints) and the bridge (components/mavlink_bridge,
// it reads the vehicle's HEARTBEAT, LOCAL_POSITION_NED, ATTITUDE and
// COMMAND_ACK). The input is parsed as one stream; each frame goes to both,
// time advancing by (seq % 64) × 20 ms before it, so timeouts fire too.
// libFuzzer's entry point; ctest runs the standalone driver (fuzz_mavlink_peers_short).
//
// Acceptable: anything but a crash, a hang, an exception, or these (abort): the
// emulator moving while not armed and in OFFBOARD, a non-finite command, a
// HEARTBEAT whose custom_mode is not the emulator's, the bridge passing a
// setpoint while its inputs say hold, or a non-zero hold.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_parser.h"
#include "components/mavlink/mavlink_px4.h"
#include "components/mavlink_bridge/mavlink_bridge.h"
#include "components/sim_px4/px4_offboard_emulator.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using namespace flisp::mavlink;

enum Outcome : int { kNoFrame, kFrames, kOffboard };
int g_outcome = kNoFrame;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "mavlink_peers_fuzz: %s\n", what);
  std::abort();
}

void append(std::string& input, const std::vector<std::uint8_t>& frame) {
  input.append(reinterpret_cast<const char*>(frame.data()), frame.size());
}

// Seeds: what each side really sends. A companion's entry sequence with
// setpoints in both frames (to the emulator), and the emulator's answers and
// telemetry (to the bridge).
std::vector<std::string> seeds() {
  Sender companion{1, 191, 0};
  std::string entry;
  for (int i = 0; i < 5; ++i) append(entry, encode_message(companion, velocity_setpoint_ned({1, 0, 0, 0.1f}, i, 1, 1)));
  append(entry, encode_message(companion, set_offboard_mode_command(1, 1)));
  append(entry, encode_message(companion, arm_command(1, 1, true)));
  SetPositionTargetLocalNed body = velocity_setpoint_ned({0, 1, 0, 0}, 9, 1, 1);
  body.coordinate_frame = kMavFrameBodyNed;
  append(entry, encode_message(companion, body));
  append(entry, encode_message(companion, companion_heartbeat()));

  flisp::sim::Px4EmulatorParams params;
  params.armed_at_start = true;
  flisp::sim::Px4OffboardEmulator px4(params, 0.0);
  flisp::sim::VehicleTruth truth;
  truth.position[2] = 2.0;
  px4.set_truth(truth);
  Parser to_px4([&](const Frame& f) { px4.handle(f, 0.0); });
  to_px4.feed(reinterpret_cast<const std::uint8_t*>(entry.data()), entry.size());
  std::string vehicle;
  for (int i = 0; i < 60; ++i) {
    px4.tick(i * 0.02);
    for (const auto& d : px4.take_outgoing()) append(vehicle, d);
  }
  return {entry, vehicle, entry + vehicle};
}

flisp::mavlink_bridge::BridgeParams bridge_params() {
  flisp::mavlink_bridge::BridgeParams p;
  p.safety.use_cloud = false;
  return p;
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"mavlink_peers_fuzz_driver", "mavlink_peers_fuzz_crash.bin",
                                 {"gave no frame", "gave frames", "reached OFFBOARD"}, &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  double t = 0.0;
  flisp::sim::Px4OffboardEmulator px4(flisp::sim::Px4EmulatorParams{}, t);
  flisp::mavlink_bridge::MavlinkBridge bridge(bridge_params(), t);
  std::size_t frames = 0;
  bool reached_offboard = false;
  Parser parser([&](const Frame& f) {
    ++frames;
    t += (f.seq % 64) * 0.02;
    px4.handle(f, t);
    bridge.handle(f, t);
    px4.tick(t);
    for (const auto& d : px4.take_outgoing()) {
      Parser own([&](const Frame& out) {
        if (const auto hb = decode_as<Heartbeat>(out); hb && hb->custom_mode != px4.custom_mode()) {
          fail("a HEARTBEAT with another custom_mode than the emulator's");
        }
      });
      own.feed(d);
      own.finish();
    }
    const flisp::sim::VelocityCommand c = px4.command();
    if (!c.hold && !(px4.armed() && px4.offboard())) fail("the emulator moves while not armed in OFFBOARD");
    for (const double v : {c.velocity_enu[0], c.velocity_enu[1], c.velocity_enu[2], c.yaw_rate}) {
      if (!std::isfinite(v)) fail("a non-finite command");
    }
    reached_offboard |= px4.offboard();
    // No safety inputs were given: every setpoint the bridge sends is a hold.
    bridge.stream(t);
    if (!bridge.decision().hold) fail("the bridge passed a setpoint without inputs");
    if (!bridge.last_setpoint().velocity.isZero() || bridge.last_setpoint().yaw_rate != 0.0) fail("a hold that moves");
    bridge.take_events();
  });
  parser.feed(data, size);
  parser.finish();
  g_outcome = frames == 0 ? kNoFrame : reached_offboard ? kOffboard : kFrames;
  return 0;
}

// The whole simulator in lock-step, spread over three processes that talk
// through Fast DDS: the same seed gives the same run, message for message and
// bit for bit; another seed gives another run. DDS domains 55-57.
#include <catch2/catch.hpp>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/deployment.h"
#include "core/runtime/process.h"
#include "tests/sim_system/sim_probes.h"
#include "tests/support/child_process.h"

namespace flisp::sim::test {
namespace {

using namespace std::chrono_literals;

constexpr double kDurationS = 2.0;

std::string deployment(int domain_id, int seed) {
  const std::string world = flisp::test::source_path("config/worlds/straight_one_person.yaml");
  const std::string s = std::to_string(seed);
  return "name: lockstep_sim\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "clock: {mode: lockstep}\n"
         "processes:\n"
         "  - name: control\n"
         "    components:\n"
         "      - name: clock\n"
         "        type: core/sim_clock\n"
         "        params: {step_s: 0.01, real_time_factor: 0, duration_s: " + std::to_string(kDurationS) +
         ", lockstep_processes: [control, vehicles, sensors]}\n"
         "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n"
         "      - name: driver\n"
         "        type: test/sim_driver\n"
         "        remap: {ugv_cmd: ugv/cmd_vel, uav_cmd: uav/setpoint, gimbal_cmd: gimbal/command}\n"
         "      - name: digest\n"
         "        type: test/sim_digest\n"
         "        remap: {cloud: os/points, ugv_truth: sim/ugv/ground_truth, ugv_odometry: ugv/odometry,\n"
         "                imu: os/imu, uav_truth: sim/uav/ground_truth, gimbal_state: gimbal/state,\n"
         "                image: gimbal/image, gimbal_cloud: gimbal/points}\n"
         "  - name: vehicles\n"
         "    components:\n"
         "      - name: ugv\n"
         "        type: sim/ugv\n"
         "        params: {world: " + world + ", seed: " + s + "}\n"
         "        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,\n"
         "                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,\n"
         "                collision: sim/collision}\n"
         "      - name: uav\n"
         "        type: sim/uav\n"
         "        params: {world: " + world + ", seed: " + s + "}\n"
         "        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth, collision: sim/uav/collision}\n"
         "  - name: sensors\n"
         "    components:\n"
         "      - name: lidar\n"
         "        type: sim/os1_lidar\n"
         "        params: {world: " + world + ", seed: " + s + "}\n"
         "        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: os/points}\n"
         "      - name: gimbal\n"
         "        type: sim/gimbal_rig\n"
         "        params: {world: " + world + ", seed: " + s + "}\n"
         "        remap: {ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
         "                command: gimbal/command, state: gimbal/state, image: gimbal/image,\n"
         "                cloud: gimbal/points}\n";
}

Digest run(int domain_id, int seed) {
  reset_digest();
  const core::Deployment d = core::parse_deployment(deployment(domain_id, seed), "lockstep_sim.yaml");
  std::vector<std::unique_ptr<core::runtime::Process>> processes;
  for (const char* name : {"control", "vehicles", "sensors"}) {
    processes.push_back(std::make_unique<core::runtime::Process>(d, name));
  }
  for (auto& p : processes) p->start();
  // The last cloud of the run is stamped at the start of the last sweep.
  const bool finished = flisp::test::wait_until(
      [] { return digest_count("cloud") >= static_cast<std::size_t>(kDurationS * 10) - 1; }, 120s);
  // Let the last step's messages arrive, then stop.
  flisp::test::wait_until([] { return false; }, 500ms);
  for (auto& p : processes) p->stop();
  REQUIRE(finished);
  return take_digest();
}

}  // namespace

TEST_CASE("a seeded lock-step simulation repeats exactly across processes") {
  const Digest first = run(55, 7);
  const Digest second = run(56, 7);
  for (const char* topic : {"cloud", "ugv_truth", "ugv_odometry", "imu", "uav_truth", "gimbal_state",
                            "image", "gimbal_cloud"}) {
    INFO("topic " << topic);
    REQUIRE(first.count(topic) == 1);
    REQUIRE(second.count(topic) == 1);
    // Both runs were stopped after the clock's last tick, so they saw every step.
    CHECK(first.at(topic).size() == second.at(topic).size());
    CHECK(first.at(topic) == second.at(topic));
  }
  // The vehicles moved (equal digests of a standing world would prove little).
  std::set<uint64_t> ugv_poses;
  for (const auto& [stamp, hash] : first.at("ugv_truth")) ugv_poses.insert(hash);
  CHECK(ugv_poses.size() > first.at("ugv_truth").size() / 2);
  // Rates, in simulated time, as configured.
  CHECK(first.at("imu").size() >= 190);
  CHECK(first.at("cloud").size() >= 19);
  CHECK(first.at("image").size() >= 55);

  SECTION("another seed gives other noise") {
    const Digest other = run(57, 8);
    CHECK(other.at("cloud") != first.at("cloud"));
    CHECK(other.at("imu") != first.at("imu"));
  }
}

}  // namespace flisp::sim::test

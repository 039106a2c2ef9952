// `flisp replay` and config/deployments/replay.yaml as users run them, with the
// real `flisp record`: a recording replayed and recorded again gives back every
// message byte for byte, and the UGV planner of replay.yaml plans on a
// recording of the simulator. DDS domains 217-219.
#include <catch2/catch.hpp>

#include <signal.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/recording/mcap_source.h"
#include "components/recording/replay/cdr_deserializer.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "tests/recording/replay/recording_files.h"
#include "tests/support/child_process.h"

namespace flisp::recording::replay::test {
namespace {

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

constexpr core::TimeNs kMs = 1'000'000;

struct FileContents {
  std::map<std::string, std::string> types;                          // topic -> DDS type name
  std::map<std::string, std::vector<std::vector<uint8_t>>> messages;  // topic -> data, in order
  std::map<std::string, std::vector<int64_t>> log_times;
};

FileContents read_recording(const std::string& path) {
  const std::unique_ptr<MessageSource> source = open_mcap_source(path);
  FileContents contents;
  for (const RecordedTopic& topic : source->topics()) contents.types[topic.topic] = topic.dds_type_name;
  RecordedMessage message;
  while (source->next(message)) {
    const std::string& topic = source->topics().at(message.topic_index).topic;
    contents.messages[topic].push_back(message.data);
    contents.log_times[topic].push_back(message.log_time_ns);
  }
  return contents;
}

// 20 clouds of 64 x 256 points at 10 Hz (each different) and 200 IMU samples at 100 Hz.
void write_sensor_recording(const std::string& path) {
  std::vector<RecordedMessage> messages;
  const core::TimeNs start = 1'700'000'000'000'000'000;
  for (uint32_t n = 0; n < 200; ++n) {
    const core::TimeNs t = start + n * 10 * kMs;
    if (n % 10 == 0) {
      msg::PointCloud cloud = cloud::make_xyzi_cloud(64, 256);
      for (uint32_t row = 0; row < 64; ++row) {
        for (uint32_t col = 0; col < 256; ++col) {
          cloud::set_xyzi(cloud, row, col, 0.1f * col + n, 0.2f * row, -1.0f, static_cast<float>(n % 7));
        }
      }
      cloud.header().seq(n / 10);
      cloud.header().stamp(core::to_msg_time(t));
      cloud.header().frame_id("os_lidar");
      messages.push_back({0, t, t, to_cdr(cloud)});
    }
    msg::Imu imu;
    imu.header().seq(n);
    imu.header().stamp(core::to_msg_time(t));
    imu.header().frame_id("os_imu");
    imu.linear_acceleration().z(9.81 + 1e-4 * n);
    messages.push_back({1, t + kMs, t, to_cdr(imu)});
  }
  write_recording(path, {topic_of<msg::PointCloud>("os/points"), topic_of<msg::Imu>("os/imu")}, messages);
}

TEST_CASE("record -> replay -> record gives back every message byte for byte") {
  const std::string dir = flisp::test::make_temp_dir("replay_roundtrip");
  const std::string original = dir + "/original.mcap";
  const std::string again = dir + "/again.mcap";
  write_sensor_recording(original);

  ChildProcess record({flisp::test::flisp_program(), "record", "-a", "--domain", "217", "-o", again});
  REQUIRE(record.wait_for_output("writing", 20s));
  ChildProcess replay({flisp::test::flisp_program(), "replay", original, "--domain", "217",
                       "--wait-readers", "20"});
  const int replay_status = replay.wait_exit(60s);
  INFO("flisp replay printed:\n" << replay.output());
  REQUIRE(replay_status == 0);
  CHECK_THAT(replay.output(), Catch::Contains("220 messages"));
  record.send_signal(SIGINT);
  const int record_status = record.wait_exit(30s);
  INFO("flisp record printed:\n" << record.output());
  REQUIRE(record_status == 0);

  const FileContents before = read_recording(original);
  const FileContents after = read_recording(again);
  CHECK(after.types == before.types);
  for (const auto& [topic, messages] : before.messages) {
    INFO("topic " << topic);
    const auto& replayed = after.messages.at(topic);
    REQUIRE(replayed.size() == messages.size());
    for (std::size_t i = 0; i < messages.size(); ++i) {
      INFO("message " << i);
      CHECK(replayed[i] == messages[i]);
    }
  }
  // Paced as recorded: 1.9 s from the first cloud to the last (timer jitter and
  // a loaded machine make it later, never much earlier).
  const auto& cloud_times = after.log_times.at("os/points");
  CHECK(cloud_times.back() - cloud_times.front() >= 1800 * kMs);
  std::filesystem::remove_all(dir);
}

// The simulator's UGV, OS1-64 and UAV (the LiDAR sees it) on the straight world,
// simulated time at real-time pace, on `domain`.
std::string write_sim_deployment(const std::string& dir, int domain) {
  const std::string world = flisp::test::source_path("config/worlds/straight.yaml");
  const std::string file = dir + "/sim.yaml";
  flisp::test::write_file(
      file, "name: replay_sim\n"
            "domain_id: " + std::to_string(domain) + "\n"
            "clock: {mode: simulated, topic: flisp/clock}\n"
            "transport: {interfaces: [127.0.0.1], shm_segment_mib: 32}\n"
            "processes:\n"
            "  - name: sim\n"
            "    components:\n"
            "      - {name: clock, type: core/sim_clock, params: {step_s: 0.01, real_time_factor: 1.0},\n"
            "         remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}}\n"
            "      - name: ugv\n"
            "        type: sim/ugv\n"
            "        params: {world: " + world + ", seed: 1}\n"
            "        remap: {cmd_vel: ugv/cmd_vel, ground_truth: sim/ugv/ground_truth, odometry: ugv/odometry,\n"
            "                imu: os/imu, progress: sim/ugv/progress, centreline: sim/centreline,\n"
            "                collision: sim/ugv/collision}\n"
            "      - name: uav\n"
            "        type: sim/uav\n"
            "        params: {world: " + world + ", seed: 2}\n"
            "        remap: {setpoint: uav/setpoint, ground_truth: sim/uav/ground_truth,\n"
            "                collision: sim/uav/collision}\n"
            "      - name: lidar\n"
            "        type: sim/os1_lidar\n"
            "        params: {world: " + world + ", columns: 1024, rate_hz: 10, seed: 3}\n"
            "        remap: {pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth, cloud: os/points}\n"
            "external_topics: [ugv/cmd_vel, uav/setpoint]\n");
  return file;
}

TEST_CASE("replay.yaml's planner plans on a recording of the simulator") {
  const std::string dir = flisp::test::make_temp_dir("replay_planner");
  const std::string sensors = dir + "/sim.mcap";
  const std::string statuses = dir + "/status.mcap";
  {
    ChildProcess sim({flisp::test::flisp_program(), "run", write_sim_deployment(dir, 218)});
    INFO("flisp run (simulator) printed:\n" << sim.output());
    REQUIRE(sim.wait_for_output("started [0-9]+ component", 60s));
    ChildProcess record({flisp::test::flisp_program(), "record", "os/points", "os/imu", "--domain", "218",
                         "--duration", "5", "-o", sensors});
    INFO("flisp record printed:\n" << record.output());
    REQUIRE(record.wait_exit(60s) == 0);
    sim.send_signal(SIGTERM);
    CHECK(sim.wait_exit(30s) == 0);
  }
  const FileContents recorded = read_recording(sensors);
  REQUIRE(recorded.messages.count("os/points") == 1);
  REQUIRE(recorded.messages.at("os/points").size() >= 10);

  // flisp check passes before the recording exists (outputs) and with it.
  const std::string deployment = flisp::test::source_path("config/deployments/replay.yaml");
  for (const std::string& file : {dir + "/not_yet.mcap", sensors}) {
    ChildProcess check({flisp::test::flisp_program(), "check", deployment, "--recording", file});
    const int status = check.wait_exit(60s);
    INFO("flisp check --recording " << file << " printed:\n" << check.output());
    CHECK(status == 0);
  }
  ChildProcess record({flisp::test::flisp_program(), "record", "ugv/status", "--domain", "219", "-o", statuses});
  REQUIRE(record.wait_for_output("writing", 20s));
  // Looped, so that the status recorder, which joins once discovery shows it
  // the planner's writer, sees frames however long that takes on a busy machine.
  ChildProcess run({flisp::test::flisp_program(), "run", deployment, "--domain", "219", "--recording", sensors,
                    "--loop", "true"});
  const bool ten_written = record.wait_for_output(R"(ugv/status [0-9]+/[1-9][0-9]+/)", 90s);
  run.send_signal(SIGTERM);
  const int run_status = run.wait_exit(30s);
  record.send_signal(SIGINT);
  const int record_status = record.wait_exit(30s);
  INFO("flisp run replay.yaml printed:\n" << run.output());
  INFO("flisp record printed:\n" << record.output());
  CHECK(ten_written);
  CHECK(run_status == 0);
  REQUIRE(record_status == 0);

  // The planner's statuses, as it published them: one per cloud it paired with
  // an IMU sample (a stale-input one when a pass's jump back in stamps leaves
  // a cloud unpaired); the UGV stands in a straight tunnel, so it plans.
  const FileContents planned = read_recording(statuses);
  REQUIRE(planned.messages.count("ugv/status") == 1);
  const CdrDeserializer deserializer(core::type_info<msg::PlannerStatus>());
  std::size_t planned_ok = 0;
  for (const auto& bytes : planned.messages.at("ugv/status")) {
    const auto status = std::static_pointer_cast<const msg::PlannerStatus>(deserializer.deserialize(bytes));
    CHECK(status->planner() == "flisp");
    if (status->state() == msg::PLANNER_OK || status->state() == msg::PLANNER_DEGRADED) ++planned_ok;
  }
  INFO(planned.messages.at("ugv/status").size() << " statuses");
  CHECK(planned_ok >= 5);
  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

}  // namespace
}  // namespace flisp::recording::replay::test

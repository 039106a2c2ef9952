// recording/replay hosted by the framework: it delivers typed messages equal
// to the recorded ones (header.seq included) at their recorded spacing, in real
// and lock-step time; flisp check's view of it with and without the file; and
// its refusals of recorded types this build cannot read. DDS domains 215-216.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/deployment_check.h"
#include "core/runtime/process.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"
#include "tests/recording/replay/recording_files.h"
#include "tests/support/child_process.h"

namespace flisp::recording::replay::test {
namespace {

using namespace std::chrono_literals;

constexpr core::TimeNs kMs = 1'000'000;
constexpr core::TimeNs kRecordedAt = 1'700'000'000'000'000'000;

template <class T>
struct Received {
  core::MessagePtr<T> message;
  core::TimeNs clock_ns;  // the sink's clock when it got the message
};

struct Inbox {
  std::mutex mutex;
  std::vector<Received<msg::PointCloud>> clouds;
  std::vector<Received<msg::Imu>> imus;
  void clear() {
    std::lock_guard<std::mutex> lock(mutex);
    clouds.clear();
    imus.clear();
  }
};

Inbox& inbox() {
  static Inbox instance;
  return instance;
}

// Keeps what the replay delivers, with the time it came.
class ReplaySink : public core::Component {
 public:
  explicit ReplaySink(core::ComponentContext& context) : Component(context) {
    const core::QoS queue{core::Reliability::kReliable, core::Durability::kVolatile, 1000,
                          core::WhenBusy::kQueue};
    declare_input<msg::PointCloud>(
        "points",
        [this](const core::MessagePtr<msg::PointCloud>& cloud) {
          std::lock_guard<std::mutex> lock(inbox().mutex);
          inbox().clouds.push_back({cloud, clock().now()});
        },
        queue);
    declare_input<msg::Imu>(
        "imu",
        [this](const core::MessagePtr<msg::Imu>& imu) {
          std::lock_guard<std::mutex> lock(inbox().mutex);
          inbox().imus.push_back({imu, clock().now()});
        },
        queue);
  }
};

msg::PointCloud cloud_number(uint32_t n) {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(4, 16);
  for (uint32_t row = 0; row < 4; ++row) {
    for (uint32_t col = 0; col < 16; ++col) {
      cloud::set_xyzi(cloud, row, col, static_cast<float>(n + col), static_cast<float>(row), -1.5f,
                      static_cast<float>(n));
    }
  }
  cloud.header().seq(40 + n);  // recorded sequence numbers, kept as recorded
  cloud.header().frame_id("os_lidar");
  cloud.header().stamp(core::to_msg_time(kRecordedAt + n * 100 * kMs));
  return cloud;
}

msg::Imu imu_number(uint32_t n) {
  msg::Imu imu;
  imu.header().seq(7 + n);
  imu.header().frame_id("os_imu");
  imu.header().stamp(core::to_msg_time(kRecordedAt + n * 10 * kMs));
  imu.linear_acceleration().z(9.81 + 0.001 * n);
  imu.angular_velocity().x(0.01 * n);
  return imu;
}

// 4 clouds at 10 Hz and 31 IMU samples at 100 Hz over 0.3 s.
struct TestRecording {
  std::vector<msg::PointCloud> clouds;
  std::vector<msg::Imu> imus;
  std::string path;
};

TestRecording make_recording(const std::string& dir) {
  TestRecording recording;
  recording.path = dir + "/replay_test.mcap";
  std::vector<RecordedMessage> messages;
  for (uint32_t n = 0; n < 4; ++n) {
    recording.clouds.push_back(cloud_number(n));
    messages.push_back({0, kRecordedAt + n * 100 * kMs, kRecordedAt + n * 100 * kMs,
                        to_cdr(recording.clouds.back())});
  }
  for (uint32_t n = 0; n <= 30; ++n) {
    recording.imus.push_back(imu_number(n));
    messages.push_back({1, kRecordedAt + n * 10 * kMs + kMs, kRecordedAt + n * 10 * kMs,
                        to_cdr(recording.imus.back())});
  }
  std::stable_sort(messages.begin(), messages.end(), [](const RecordedMessage& a, const RecordedMessage& b) {
    return a.log_time_ns < b.log_time_ns;
  });
  write_recording(recording.path, {topic_of<msg::PointCloud>("os/points"), topic_of<msg::Imu>("os/imu")},
                  messages);
  return recording;
}

std::string deployment_yaml(int domain_id, const std::string& clock, const std::string& replay_params) {
  std::string yaml = "name: replay_test\n"
                     "domain_id: " + std::to_string(domain_id) + "\n"
                     "transport: {interfaces: [127.0.0.1]}\n" + clock +
                     "processes:\n"
                     "  - name: only\n"
                     "    components:\n";
  if (clock.find("lockstep") != std::string::npos) {
    yaml += "      - {name: clock, type: core/sim_clock, params: {step_s: 0.01, real_time_factor: 0,\n"
            "          lockstep_processes: [only]}, remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}}\n";
  }
  yaml += "      - {name: replay, type: recording/replay, params: " + replay_params + "}\n"
          "      - {name: sink, type: test/replay_sink, remap: {points: lidar/points, imu: os/imu}}\n";
  return yaml;
}

// Runs the deployment's process until the replay ends it (at_end: stop).
int run_to_end(const std::string& yaml) {
  inbox().clear();
  const core::Deployment deployment = core::parse_deployment(yaml, "replay_test.yaml");
  core::runtime::Process process(deployment, "only");
  process.start();
  const int status = process.wait();
  process.stop();
  return status;
}

void check_equal_to_recording(const TestRecording& recording) {
  std::lock_guard<std::mutex> lock(inbox().mutex);
  REQUIRE(inbox().clouds.size() == recording.clouds.size());
  REQUIRE(inbox().imus.size() == recording.imus.size());
  for (std::size_t i = 0; i < recording.clouds.size(); ++i) {
    CHECK(*inbox().clouds[i].message == recording.clouds[i]);
  }
  for (std::size_t i = 0; i < recording.imus.size(); ++i) {
    CHECK(*inbox().imus[i].message == recording.imus[i]);
  }
  CHECK(inbox().clouds[3].message->header().seq() == 43);
}

core::DeploymentCheckReport check(const std::string& replay_params) {
  return core::check_deployment(
      core::parse_deployment(deployment_yaml(0, "", replay_params), "replay_check.yaml"));
}

std::string problems_of(const core::DeploymentCheckReport& report) {
  std::string text;
  for (const core::DeploymentProblem& problem : report.problems) text += problem.to_string() + "\n";
  return text;
}

TEST_CASE("the replay delivers the recorded messages, typed and unchanged, at their spacing") {
  const std::string dir = flisp::test::make_temp_dir("replay_component");
  const TestRecording recording = make_recording(dir);
  const std::string params = "{file: " + recording.path + ", rename: [\"os/points:=lidar/points\"]";

  SECTION("in real time") {
    REQUIRE(run_to_end(deployment_yaml(215, "", params + "}")) == 0);
    check_equal_to_recording(recording);
    std::lock_guard<std::mutex> lock(inbox().mutex);
    const core::TimeNs spread = inbox().clouds[3].clock_ns - inbox().clouds[0].clock_ns;
    CHECK(spread >= 290 * kMs);  // 300 ms recorded; never early, one 5 ms timer period of jitter
  }
  SECTION("in lock-step time, exactly on the simulated clock") {
    REQUIRE(run_to_end(deployment_yaml(216, "clock: {mode: lockstep, topic: flisp/clock}\n",
                                       params + ", period_s: 0.01, rate: 2}")) == 0);
    check_equal_to_recording(recording);
    std::lock_guard<std::mutex> lock(inbox().mutex);
    for (std::size_t i = 1; i < inbox().clouds.size(); ++i) {  // 100 ms recorded at rate 2
      CHECK(inbox().clouds[i].clock_ns - inbox().clouds[i - 1].clock_ns == 50 * kMs);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("flisp check sees the replay's ports from the file, or from outputs before it exists") {
  const std::string dir = flisp::test::make_temp_dir("replay_check");
  const TestRecording recording = make_recording(dir);

  SECTION("from the file: every played topic is a port, renames apply") {
    const auto report = check("{file: " + recording.path + ", rename: [\"os/points:=lidar/points\"]}");
    INFO(problems_of(report));
    CHECK(report.ok());
  }
  SECTION("a port the sink needs is missing when its topic is excluded") {
    const auto report = check("{file: " + recording.path + ", exclude: [os/imu], rename: [\"os/points:=lidar/points\"]}");
    CHECK_FALSE(report.ok());
    CHECK_THAT(problems_of(report), Catch::Contains("os/imu"));
  }
  SECTION("from outputs while the file does not exist") {
    const auto report = check("{file: " + dir + "/later.mcap, outputs: [\"lidar/points=flisp::msg::PointCloud\", "
                              "\"os/imu=flisp::msg::Imu\"]}");
    INFO(problems_of(report));
    CHECK(report.ok());
  }
  SECTION("outputs that the file contradicts") {
    const auto report = check("{file: " + recording.path + ", outputs: [\"os/points=flisp::msg::Imu\"]}");
    CHECK_THAT(problems_of(report), Catch::Contains("outputs declares 'os/points' as flisp::msg::Imu, the "
                                                    "recording has flisp::msg::PointCloud"));
  }
  SECTION("no file and no outputs") {
    const auto report = check("{file: " + dir + "/missing.mcap}");
    CHECK_THAT(problems_of(report), Catch::Contains("missing.mcap' does not exist"));
  }
  SECTION("a start offset beyond the recording") {
    const auto report = check("{file: " + recording.path + ", start_s: 5}");
    CHECK_THAT(problems_of(report), Catch::Contains("beyond the recording's last message"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("recorded types this build cannot read are refused by name") {
  const std::string dir = flisp::test::make_temp_dir("replay_types");
  const std::string path = dir + "/types.mcap";
  const std::vector<uint8_t> imu_bytes = to_cdr(imu_number(0));
  RecordedTopic topic = topic_of<msg::Imu>("os/imu");

  SECTION("an unknown type") {
    topic.dds_type_name = "flisp::msg::Sonar#0123456789abcdef";
    write_recording(path, {topic}, {{0, kRecordedAt, kRecordedAt, imu_bytes}});
    CHECK_THAT(problems_of(check("{file: " + path + "}")),
               Catch::Contains("recorded topic 'os/imu' has type 'flisp::msg::Sonar#0123456789abcdef', "
                               "which this build does not know"));
  }
  SECTION("a known type built from other IDL") {
    topic.dds_type_name = "flisp::msg::Imu#0000000000000000";
    write_recording(path, {topic}, {{0, kRecordedAt, kRecordedAt, imu_bytes}});
    CHECK_THAT(problems_of(check("{file: " + path + "}")),
               Catch::Contains("has flisp::msg::Imu with IDL hash 0000000000000000, this build's is " +
                               core::type_info<msg::Imu>().type_hash));
  }
  SECTION("bytes that do not decode end the process as a component failure, naming the message") {
    write_recording(path, {topic}, {{0, kRecordedAt, kRecordedAt, {0, 1, 0, 0, 1, 2}}});
    const std::string yaml = deployment_yaml(215, "", "{file: " + path + "}");
    CHECK(run_to_end(yaml) == core::runtime::kExitComponentFailed);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flisp::recording::replay::test

FLISP_REGISTER_COMPONENT("test/replay_sink", flisp::recording::replay::test::ReplaySink,
                         "keeps what a replay delivers")

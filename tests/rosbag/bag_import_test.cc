// `flisp bag import`, `flisp info` and replay.yaml on python3-rosbag's bags: the MCAP file
// an import writes holds exactly the messages the bag source gives (topics,
// types, IDL, times, CDR bytes), and the MCAP project's own reader
// (@mcap/core, CRCs on) agrees with ours on every message.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "components/recording/mcap_source.h"
#include "components/rosbag/bag_source.h"
#include "tests/recording/independent_check.h"
#include "tests/rosbag/bag_test_files.h"
#include "tests/support/child_process.h"

namespace flisp::rosbag {
namespace {

using Catch::Contains;
using namespace std::chrono_literals;

struct Run {
  int status;
  std::string output;
};

Run flisp(std::vector<std::string> args) {
  args.insert(args.begin(), flisp::test::flisp_program());
  flisp::test::ChildProcess child(args);
  const int status = child.wait_exit(60s);
  return {status, child.output()};
}

std::string scratch_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flisp_bag_import_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST_CASE("flisp bag import writes every selected message into MCAP, byte for byte", "[rosbag][apps]") {
  for (const std::string& name : test::bag_names()) {
    for (const std::string compression : {"zstd", "lz4", "none"}) {
      DYNAMIC_SECTION(name << " into " << compression) {
        const std::string output = scratch_file(name + "_" + compression + ".mcap");
        const Run run = flisp({"bag", "import", test::bag_path(name), "-o", output, "--compression",
                               compression, "--topic", "/os1_cloud_node/points=ugv/lidar/points", "--topic",
                               "/os1_cloud_node/imu=ugv/imu", "--topic", "/plain/points"});
        INFO(run.output);
        REQUIRE(run.status == 0);
        CHECK_THAT(run.output, Contains("messages on 3 topics"));

        BagTopicSelection selection;
        for (const char* mapping :
             {"/os1_cloud_node/points=ugv/lidar/points", "/os1_cloud_node/imu=ugv/imu", "/plain/points"}) {
          selection.topics.push_back(parse_bag_topic_mapping(mapping));
        }
        const auto bag = open_bag_source(test::bag_path(name), selection);
        const auto mcap = recording::open_mcap_source(output);
        REQUIRE(mcap->topics().size() == bag->topics().size());
        for (std::size_t i = 0; i < bag->topics().size(); ++i) {
          CHECK(mcap->topics()[i].topic == bag->topics()[i].topic);
          CHECK(mcap->topics()[i].dds_type_name == bag->topics()[i].dds_type_name);
          CHECK(mcap->topics()[i].idl_text == bag->topics()[i].idl_text);
        }
        recording::RecordedMessage from_bag;
        recording::RecordedMessage from_mcap;
        std::size_t messages = 0;
        while (bag->next(from_bag)) {
          REQUIRE(mcap->next(from_mcap));
          CHECK(from_mcap.topic_index == from_bag.topic_index);
          CHECK(from_mcap.log_time_ns == from_bag.log_time_ns);
          CHECK(from_mcap.publish_time_ns == from_bag.publish_time_ns);
          CHECK(from_mcap.data == from_bag.data);
          ++messages;
        }
        CHECK_FALSE(mcap->next(from_mcap));
        CHECK(messages == 30);  // make_test_bags.py: 5 + 5 clouds and 20 IMU samples
        recording::test::check_with_mcap_core(output);
        std::filesystem::remove(output);
      }
    }
  }
}

TEST_CASE("flisp info reads bags as well as MCAP files", "[rosbag][apps]") {
  const Run run = flisp({"info", test::bag_path("ouster_lz4")});
  INFO(run.output);
  CHECK(run.status == 0);
  CHECK_THAT(run.output, Contains("ROS bag 2.0"));
  CHECK_THAT(run.output, Contains("/os1_cloud_node/imu") && Contains("sensor_msgs/Imu"));
  CHECK_THAT(run.output, Contains("imports as flisp::msg::Imu"));
  CHECK_THAT(run.output, Contains("does not import"));  // the std_msgs/String topic
}

// config/deployments/replay.yaml as its comment tells to run it on the paper's
// dataset: the bag's cloud and IMU renamed to the planner's inputs, in
// lock-step, the process ending after the last message. DDS domain 229.
TEST_CASE("replay.yaml feeds a bag's cloud and IMU to the planner", "[rosbag][apps]") {
  const Run run = flisp({"run", flisp::test::source_path("config/deployments/replay.yaml"), "--recording",
                         test::bag_path("ouster_lz4"), "--cloud_topic", "os1_cloud_node/points", "--imu_topic",
                         "os1_cloud_node/imu", "--pace", "fast", "--domain", "229"});
  INFO(run.output);
  CHECK(run.status == 0);
  CHECK_THAT(run.output, Contains("replayed '" + test::bag_path("ouster_lz4") + "': 25 messages"));
  // The planner saw them: the test bag's clouds are no tunnel, so it refuses to plan, saying why.
  CHECK_THAT(run.output, Contains("[ugv/ugv_planner] planner"));
}

TEST_CASE("flisp bag import: usage and write errors", "[rosbag][apps]") {
  Run run = flisp({"bag", "import", test::bag_path("ouster_none")});
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Contains("import needs -o FILE.mcap"));
  run = flisp({"bag", "import", test::bag_path("ouster_none"), "-o", "/nonexistent-dir/out.mcap"});
  CHECK(run.status == 1);
  CHECK_THAT(run.output, Contains("/nonexistent-dir/out.mcap"));
  run = flisp({"bag", "import", test::bag_path("ouster_none"), "-o", scratch_file("x.mcap"), "--compression", "bz2"});
  CHECK(run.status == 2);
}

}  // namespace
}  // namespace flisp::rosbag

// `flisp bag info` and `flisp bag check` as a child process on python3-rosbag's
// bags: what they print and their exit statuses.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <vector>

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

Run flisp_bag(std::vector<std::string> args) {
  args.insert(args.begin(), {flisp::test::flisp_program(), "bag"});
  flisp::test::ChildProcess child(args);
  const int status = child.wait_exit(60s);
  return {status, child.output()};
}

TEST_CASE("flisp bag info", "[rosbag][apps]") {
  const Run run = flisp_bag({"info", test::bag_path("ouster_lz4")});
  INFO(run.output);
  CHECK(run.status == 0);
  CHECK_THAT(run.output, Contains("duration:    0.440000 s"));
  CHECK_THAT(run.output, Contains("messages:    31"));
  CHECK_THAT(run.output, Contains("compression: lz4 [3 chunks"));
  CHECK_THAT(run.output, Contains("/os1_cloud_node/imu  sensor_msgs/Imu  20 msgs  44.19 Hz  -> flisp::msg::Imu"));
}

TEST_CASE("flisp bag check converts the selected topics", "[rosbag][apps]") {
  const Run run = flisp_bag({"check", test::bag_path("ouster_bz2"), "--topic", "/os1_cloud_node/imu=ugv/imu",
                             "--topic", "/plain/points"});
  INFO(run.output);
  CHECK(run.status == 0);
  CHECK_THAT(run.output, Contains("ugv/imu  flisp::msg::Imu#") && Contains("20 msgs"));
  CHECK_THAT(run.output, Contains("plain/points  flisp::msg::PointCloud#") && Contains("5 msgs"));
  CHECK_THAT(run.output, !Contains("os1_cloud_node/points"));
}

TEST_CASE("flisp bag: errors and usage", "[rosbag][apps]") {
  Run run = flisp_bag({"check", test::bags_dir() + "/bad_messages.bag", "--topic", "/bad/datatype"});
  CHECK(run.status == 1);
  CHECK_THAT(run.output, Contains("flisp bag check: " + test::bags_dir() + "/bad_messages.bag: byte ") &&
                             Contains("field 'z' has datatype 9"));
  run = flisp_bag({"info", test::bags_dir() + "/missing.bag"});
  CHECK(run.status == 1);
  CHECK_THAT(run.output, Contains("missing.bag: cannot open the bag (No such file or directory)"));
  run = flisp_bag({"info"});
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Contains("which bag? (FILE.bag)"));
  run = flisp_bag({"check", test::bag_path("ouster_bz2"), "--topic", "=ugv/imu"});
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Contains("bad topic mapping '=ugv/imu'"));
  run = flisp_bag({"play", test::bag_path("ouster_bz2")});
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Contains("unknown action 'play'"));
}

}  // namespace
}  // namespace flisp::rosbag

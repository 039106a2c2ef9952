// The demo deployment as users run it: two `flisp run` processes exchanging
// 1 MiB clouds, inspected with `flisp topic`, stopped with SIGTERM (which
// deletes their DDS participants: exit status 0).
// DDS domain 160.
#include <catch2/catch.hpp>

#include <signal.h>

#include <filesystem>
#include <regex>

#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
const char* kDeployment = R"(
name: demo_test
domain_id: 160
transport: {interfaces: [127.0.0.1]}
processes:
  - name: producer
    components:
      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: 10, rows: 64, columns: 1024}, remap: {cloud: lidar/points}}
  - name: consumer
    components:
      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 0.5}, remap: {cloud: lidar/points}}
)";

struct ToolRun {
  int status;
  std::string output;
};

ToolRun try_tool(const std::vector<std::string>& args) {
  std::vector<std::string> argv{flisp::test::flisp_program()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess tool(argv);
  const int status = tool.wait_exit(30s);
  return {status, tool.output()};
}

std::string run_tool(const std::vector<std::string>& args) {
  const ToolRun run = try_tool(args);
  INFO("flisp " << args[0] << " " << args[1] << " printed:\n" << run.output);
  REQUIRE(run.status == 0);
  return run.output;
}

}  // namespace

TEST_CASE("two processes exchange 1 MiB clouds over shared memory and stop cleanly") {
  const std::string dir = flisp::test::make_temp_dir("flisp-demo");
  const std::string file = dir + "/demo.yaml";
  flisp::test::write_file(file, kDeployment);
  const std::string flisp = flisp::test::flisp_program();

  ChildProcess consumer({flisp, "run", file, "--process", "consumer"});
  ChildProcess producer({flisp, "run", file, "--process", "producer"});
  REQUIRE(consumer.wait_for_output(R"(clouds: [1-9]\d* in the last period, .* 64x1024 with 65536 valid points; .*sequence gaps 0)", 30s));

  SECTION("topic tools see the topic, its route and its data") {
    // `list` answers after a fixed discovery wait; on a loaded machine that may
    // be too short the first time, so ask until it sees the topic.
    std::string list;
    REQUIRE(flisp::test::wait_until(
        [&] {
          list = run_tool({"topic", "list", "--deployment", file});
          return list.find("lidar/points") != std::string::npos;
        },
        30s));
    CHECK_THAT(list, Catch::Contains("flisp::msg::PointCloud#"));
    // Health is published once a second: wait until it reports the route.
    REQUIRE(flisp::test::wait_until(
        [&] {
          // Until discovery has found the topic, info exits 1: ask again.
          const ToolRun info = try_tool({"topic", "info", "lidar/points", "--deployment", file});
          return info.status == 0 &&
                 info.output.find("producer/lidar output cloud: shm") != std::string::npos &&
                 info.output.find("consumer/monitor input cloud: shm") != std::string::npos;
        },
        20s));
    const std::string echo =
        run_tool({"topic", "echo", "lidar/points", "--count", "1", "--deployment", file});
    CHECK_THAT(echo, Catch::Contains("height: 64"));
    CHECK_THAT(echo, Catch::Contains("width: 1024"));
    CHECK_THAT(echo, Catch::Contains("<1048576 bytes>"));
    CHECK_THAT(echo, Catch::Contains("frame_id: lidar"));
    const std::string hz = run_tool({"topic", "hz", "lidar/points", "--duration", "2.5", "--deployment", file});
    std::smatch rate;
    REQUIRE(std::regex_search(hz, rate, std::regex(R"(average rate: ([0-9.]+) Hz)")));
    CHECK(std::stod(rate[1]) == Approx(10.0).margin(1.5));
  }

  producer.send_signal(SIGTERM);
  consumer.send_signal(SIGTERM);
  CHECK(producer.wait_exit(15s) == 0);
  CHECK(consumer.wait_exit(15s) == 0);
  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

// ugv/flisp_planner in the built `flisp` program: `flisp component describe`
// and `flisp check`, and the planner in its own `flisp run` process fed over
// real DDS by this test's process. DDS domains 126-127.
#define FLISP_PLANNER_HARNESS_COMPONENTS
#include "tests/ugv_planner_component/planner_harness.h"

#include <catch2/catch.hpp>

#include <signal.h>

#include <regex>
#include <sstream>

#include "core/deployment.h"
#include "core/runtime/process.h"

namespace flisp::ugv::test {
namespace {

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

struct ToolRun {
  int status;
  std::string output;
};

ToolRun flisp_tool(const std::vector<std::string>& args) {
  std::vector<std::string> argv{flisp::test::flisp_program()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess tool(argv);
  const int status = tool.wait_exit(60s);
  return {status, tool.output()};
}

TEST_CASE("flisp component describe lists the planner's ports and parameters",
          "[planner_component]") {
  const ToolRun list = flisp_tool({"component", "list"});
  CHECK(list.status == 0);
  CHECK_THAT(list.output, Catch::Contains("ugv/flisp_planner"));

  const ToolRun run = flisp_tool({"component", "describe", "ugv/flisp_planner"});
  INFO(run.output);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.output, Catch::Contains("input  cloud"));
  CHECK_THAT(run.output, Catch::Contains("flisp::msg::PointCloud"));
  CHECK_THAT(run.output, Catch::Contains("input  imu"));
  CHECK_THAT(run.output, Catch::Contains("flisp::msg::Imu"));
  CHECK_THAT(run.output, Catch::Contains("output path"));
  CHECK_THAT(run.output, Catch::Contains("flisp::msg::Path"));
  CHECK_THAT(run.output, Catch::Contains("output status"));
  CHECK_THAT(run.output, Catch::Contains("flisp::msg::PlannerStatus"));
  CHECK_THAT(run.output, Catch::Contains("stale_check"));
  for (const char* parameter :
       {"max_skew_s", "stale_input_timeout_s", "stale_publish_period_s", "lidar_from_imu.roll_rad",
        "lidar_from_imu.pitch_rad", "lidar_from_imu.yaw_rad", "input.min_valid_points",
        "attitude.tunnel_diameter_m", "binning.horizon_m", "fit.path_horizon_m",
        "outliers.sigma_normal_m", "floor_projection.", "obstacles.lateral_half_width_m"}) {
    INFO(parameter);
    CHECK_THAT(run.output, Catch::Contains(parameter));
  }
  CHECK_THAT(run.output, Catch::Contains("max_skew_s") && Catch::Contains("0.05"));
  // The name column is as wide as the longest name: no name runs into its type.
  CHECK(std::regex_search(run.output, std::regex("stale_publish_period_s +double +default 0.1")));
  std::istringstream lines(run.output);
  for (std::string line; std::getline(lines, line);) {
    // Parameter lines: "  NAME  TYPE  default VALUE..." (descriptions are indented more).
    const bool parameter_line =
        line.find(" default ") != std::string::npos && std::regex_search(line, std::regex("^  \\S"));
    if (!parameter_line) continue;
    INFO(line);
    CHECK(std::regex_search(line, std::regex("^  \\S+ +\\S+ +default ")));
  }
}

TEST_CASE("flisp check accepts a deployment with the planner and refuses bad parameters",
          "[planner_component]") {
  const std::string dir = flisp::test::make_temp_dir("flisp-planner-check");
  const std::string file = dir + "/planner.yaml";
  auto deployment = [](const std::string& params) {
    return "name: planner_check\n"
           "domain_id: 127\n"
           "transport: {interfaces: [127.0.0.1]}\n"
           "processes:\n"
           "  - name: lidar\n"
           "    components:\n"
           "      - {name: lidar, type: demo/synthetic_cloud_source, remap: {cloud: lidar/points}}\n"
           "  - name: planner\n"
           "    components:\n"
           "      - name: planner\n"
           "        type: ugv/flisp_planner\n"
           "        params: " + params + "\n"
           "        remap: {cloud: lidar/points, imu: imu/data, path: ugv/path, status: ugv/status}\n"
           "external_topics: [imu/data]\n";
  };
  flisp::test::write_file(file, deployment("{max_skew_s: 0.01, attitude: {tunnel_diameter_m: 13}}"));
  const ToolRun good = flisp_tool({"check", file});
  INFO(good.output);
  CHECK(good.status == 0);

  flisp::test::write_file(file, deployment("{fit: {path_horizon_m: -1}}"));
  const ToolRun bad = flisp_tool({"check", file});
  INFO(bad.output);
  CHECK(bad.status == 1);
  CHECK_THAT(bad.output, Catch::Contains("planner.yaml:12:"));
  CHECK_THAT(bad.output, Catch::Contains("fit.path_horizon_m"));
}

TEST_CASE("the planner in its own process plans clouds sent over DDS", "[planner_component]") {
  const std::string dir = flisp::test::make_temp_dir("flisp-planner-dds");
  const std::string file = dir + "/planner.yaml";
  flisp::test::write_file(file, R"(
name: planner_dds
domain_id: 126
transport: {interfaces: [127.0.0.1]}
processes:
  - name: sensors
    components:
      - {name: feeder, type: test/planner_feeder, remap: {cloud: lidar/points, imu: imu/data}}
      - {name: sink, type: test/planner_sink, remap: {path: ugv/path, status: ugv/status}}
  - name: planner
    components:
      - name: planner
        type: ugv/flisp_planner
        params: {stale_input_timeout_s: 30}
        remap: {cloud: lidar/points, imu: imu/data, path: ugv/path, status: ugv/status}
)");
  // The sensors process runs here (its components exist only in this test);
  // the planner runs in the flisp program.
  harness().reset();
  const core::Deployment deployment = core::load_deployment(file);
  core::runtime::Process sensors(deployment, "sensors");
  sensors.start();
  ChildProcess planner({flisp::test::flisp_program(), "run", file, "--process", "planner"});

  // Until discovery completes clouds may be lost: send a frame every 200 ms
  // until one is planned, then a few more.
  const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  Seconds stamp = 1000.0;
  std::optional<Seconds> first_planned;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  int after_first = 0;
  while (std::chrono::steady_clock::now() < deadline && after_first < 5) {
    harness().send(to_cloud(scan, stamp));
    harness().send(imu_at(stamp + 0.002, scan.specific_force_mps2()));
    if (harness().wait_for(stamp, 200ms)) {
      if (!first_planned) first_planned = stamp;
      ++after_first;
    }
    stamp += 0.1;
  }
  INFO(planner.output());
  REQUIRE(first_planned);
  CHECK(after_first == 5);
  const msg::Path path = *harness().path_at(*first_planned);
  CHECK(path.status() == msg::PATH_VALID);
  CHECK(path.header().frame_id() == "os_lidar");
  REQUIRE(path.poses().size() >= 2);  // collinear points are pruned
  CHECK(path.poses().back().pose().position().x() == Approx(49.5).margin(1.5));
  for (const auto& pose : path.poses()) CHECK(std::abs(pose.pose().position().y()) < 0.05);
  CHECK(harness().status_at(*first_planned)->state() == msg::PLANNER_OK);

  // Logged once, on the change to ok, not once per frame.
  CHECK(planner.count_matches("planner ok:") == 1);

  planner.send_signal(SIGTERM);
  CHECK(planner.wait_exit(30s) == 0);
  sensors.stop();
}

}  // namespace
}  // namespace flisp::ugv::test

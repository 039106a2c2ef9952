// ugv/astar_planner and ugv/rrt_planner hosted by the framework in one process
// (feeder -> planner -> sink over the in-process topic bus, the harness of
// ugv/flisp_planner's tests), fed with synthetic tunnel scans and IMU samples:
// the same ports, messages and statuses as ugv/flisp_planner. DDS domains 180-189.
#define FLISP_PLANNER_HARNESS_COMPONENTS
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/deployment.h"
#include "core/errors.h"
#include "core/runtime/process.h"
#include "tests/ugv_planner_component/planner_harness.h"

namespace flisp::baseline::test {
namespace {

using namespace std::chrono_literals;
using ugv::test::harness;
using ugv::test::imu_at;
using ugv::test::make_tunnel_scan;
using ugv::test::ns;
using ugv::test::Seconds;
using ugv::test::to_cloud;
using ugv::test::TunnelScan;
using ugv::test::TunnelScanSpec;

std::string deployment_yaml(int domain_id, const std::string& type, const std::string& params) {
  return "name: baseline_test\n"
         "domain_id: " +
         std::to_string(domain_id) +
         "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/planner_feeder, remap: {cloud: lidar/points, imu: "
         "imu/data}}\n"
         "      - name: planner\n"
         "        type: " +
         type +
         "\n"
         "        params: " +
         params +
         "\n"
         "        remap: {cloud: lidar/points, imu: imu/data, path: ugv/path, status: ugv/status}\n"
         "      - {name: sink, type: test/planner_sink, remap: {path: ugv/path, status: "
         "ugv/status}}\n";
}

// The process of deployment_yaml(), started; stopped when it goes out of scope.
class Running {
 public:
  Running(int domain_id, const std::string& type, const std::string& params)
      : deployment_(
            core::parse_deployment(deployment_yaml(domain_id, type, params), "planner.yaml")),
        process_(deployment_, "only") {
    harness().reset();
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

struct Case {
  const char* type;
  const char* planner;
  double horizon_m;
  int domain;
};
// One planner per section; each uses its own domain.
Case planner_case(int first_domain) {
  Case chosen{"", "", 0.0, 0};
  SECTION("ugv/astar_planner") { chosen = {"ugv/astar_planner", "astar", 30.0, first_domain}; }
  SECTION("ugv/rrt_planner") { chosen = {"ugv/rrt_planner", "rrt", 25.0, first_domain + 1}; }
  return chosen;
}

const TunnelScan& straight_scan() {
  static const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  return scan;
}

TEST_CASE("a straight tunnel: a valid path to the horizon and a status with the stage timings",
          "[baseline_components]") {
  const Case c = planner_case(180);
  INFO(c.type);
  Running running(c.domain, c.type, "{}");
  const TunnelScan& scan = straight_scan();
  harness().send(to_cloud(scan, 1000.0));
  harness().send(imu_at(1000.004, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for_path(1000.0));

  const msg::Path path = *harness().path_at(1000.0);
  INFO("path reason: " << path.reason());
  CHECK(path.status() == msg::PATH_VALID);
  CHECK(path.reason().empty());
  CHECK(core::stamp_of(path) == ns(1000.0));
  CHECK(path.header().frame_id() == "os_lidar");
  REQUIRE(path.poses().size() >= 2);
  CHECK(std::hypot(path.poses().front().pose().position().x(),
                   path.poses().front().pose().position().y()) < 0.1);
  const auto& last = path.poses().back().pose().position();
  CHECK(std::hypot(last.x(), last.y()) == Approx(c.horizon_m).margin(0.6));
  for (const msg::PoseStamped& pose : path.poses()) {
    CHECK(pose.header().frame_id() == "os_lidar");
    CHECK(std::abs(pose.pose().position().y()) < 2.0);
    CHECK(pose.pose().position().z() == Approx(-1.2).margin(0.1));
  }

  const msg::PlannerStatus status = *harness().status_at(1000.0);
  INFO("status reason: " << status.reason());
  CHECK(status.state() == msg::PLANNER_OK);
  CHECK(status.planner() == c.planner);
  CHECK(status.header().frame_id() == "os_lidar");
  CHECK(status.total_duration() > 0.0);
  std::vector<std::string> stages;
  double sum = 0.0;
  for (const msg::StageTiming& stage : status.stages()) {
    stages.push_back(stage.stage());
    CHECK(stage.duration() >= 0.0);
    sum += stage.duration();
  }
  CHECK(stages == std::vector<std::string>{"convert", "rasterization", "inflation", "search"});
  CHECK(sum <= status.total_duration() + 1e-6);
}

TEST_CASE("a closed gate: stopped with an empty blocked path; an unreadable cloud: invalid input",
          "[baseline_components]") {
  const Case c = planner_case(182);
  INFO(c.type);
  Running running(c.domain, c.type, "{}");
  TunnelScanSpec spec;
  spec.gates.push_back({15.0, 0.4, 0.0, 0.0});
  const TunnelScan gate = make_tunnel_scan(spec);
  harness().send(to_cloud(gate, 1000.0));
  harness().send(imu_at(1000.0, gate.specific_force_mps2()));
  REQUIRE(harness().wait_for_path(1000.0));
  const msg::PlannerStatus status = *harness().status_at(1000.0);
  CHECK(status.state() == msg::PLANNER_STOPPED);
  CHECK_THAT(status.reason(), Catch::StartsWith("blocked: no free cell reachable"));
  CHECK(status.stages().size() == 4);
  const msg::Path path = *harness().path_at(1000.0);
  CHECK(path.status() == msg::PATH_BLOCKED);
  CHECK(path.poses().empty());
  CHECK(path.reason() == status.reason());

  // A cloud without a z field, then a good one: the component goes on.
  msg::PointCloud broken = to_cloud(straight_scan(), 1001.0);
  auto fields = broken.fields();
  fields[2].name("w");
  broken.fields(fields);
  harness().send(std::move(broken));
  harness().send(imu_at(1001.0, straight_scan().specific_force_mps2()));
  // Its answer first: the planner's cloud input keeps only the latest cloud, so
  // a 1002 sent while it is busy (a loaded machine) would replace 1001 unseen.
  REQUIRE(harness().wait_for_path(1001.0));
  harness().send(to_cloud(straight_scan(), 1002.0));
  harness().send(imu_at(1002.0, straight_scan().specific_force_mps2()));
  REQUIRE(harness().wait_for_path(1002.0));
  CHECK(harness().status_at(1001.0)->state() == msg::PLANNER_INVALID_INPUT);
  CHECK_THAT(harness().status_at(1001.0)->reason(), Catch::StartsWith("cloud: "));
  CHECK(harness().path_at(1001.0)->status() == msg::PATH_INVALID);
  CHECK(harness().status_at(1002.0)->state() == msg::PLANNER_OK);
}

TEST_CASE("an absurd specific force: invalid input, an empty invalid path",
          "[baseline_components]") {
  Running running(184, "ugv/astar_planner", "{}");
  harness().send(to_cloud(straight_scan(), 1000.0));
  harness().send(imu_at(1000.0, Eigen::Vector3d(0.0, 0.0, -9.81)));  // upside down
  REQUIRE(harness().wait_for_path(1000.0));
  const msg::PlannerStatus status = *harness().status_at(1000.0);
  CHECK(status.state() == msg::PLANNER_INVALID_INPUT);
  CHECK_THAT(status.reason(), Catch::StartsWith("specific force: "));
  CHECK(harness().path_at(1000.0)->status() == msg::PATH_INVALID);
  CHECK(harness().path_at(1000.0)->poses().empty());
}

TEST_CASE("no IMU: a stale-input status and an empty invalid path, until pairs resume",
          "[baseline_components]") {
  Running running(185, "ugv/astar_planner",
                  "{stale_input_timeout_s: 0.2, stale_publish_period_s: 0.05}");
  const TunnelScan& scan = straight_scan();
  for (int i = 0; i < 3; ++i) harness().send(to_cloud(scan, 1000.0 + 0.1 * i));
  REQUIRE(flisp::test::wait_until(
      [] { return harness().first_in(msg::PLANNER_STALE_INPUT) && harness().sent_all(); }, 10s));
  {
    const auto [status, path] = *harness().first_in(msg::PLANNER_STALE_INPUT);
    INFO(status.reason());
    CHECK_THAT(status.reason(), Catch::Contains("no cloud paired with an IMU sample"));
    CHECK(status.planner() == "astar");
    CHECK(path.status() == msg::PATH_INVALID);
    CHECK(path.poses().empty());
  }
  harness().send(to_cloud(scan, 1010.0));
  harness().send(imu_at(1010.0, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for_path(1010.0));
  CHECK(harness().status_at(1010.0)->state() == msg::PLANNER_OK);
}

std::string load_error(const std::string& type, const std::string& params) {
  try {
    const core::Deployment deployment =
        core::parse_deployment(deployment_yaml(186, type, params), "planner.yaml");
    core::runtime::Process process(deployment, "only");
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST_CASE("bad parameters fail at load, naming the field and the line", "[baseline_components]") {
  SECTION("a map field, out of its rule") {
    const std::string error = load_error("ugv/astar_planner", "{map: {resolution_m: 5}}");
    CHECK_THAT(error, Catch::Contains("planner.yaml:10:"));
    CHECK_THAT(error, Catch::Contains("map.resolution_m"));
    CHECK_THAT(error, Catch::Contains("[0.01, 1]"));
  }
  SECTION("a planner field") {
    const std::string error = load_error("ugv/rrt_planner", "{max_planning_time_s: 0}");
    CHECK_THAT(error, Catch::Contains("planner.yaml:10:"));
    CHECK_THAT(error, Catch::Contains("max_planning_time_s"));
  }
  SECTION("an RRT-only field on the A* planner is unknown") {
    const std::string error = load_error("ugv/astar_planner", "{range_m: 1}");
    CHECK_THAT(error, Catch::Contains("range_m"));
  }
  SECTION("good parameters load") {
    CHECK(
        load_error("ugv/astar_planner", "{horizon_m: 20, map: {inflation_radius_m: 0.5}}").empty());
    CHECK(load_error("ugv/rrt_planner", "{seed: 7, range_m: 2, max_skew_s: 0.01}").empty());
  }
}

}  // namespace
}  // namespace flisp::baseline::test

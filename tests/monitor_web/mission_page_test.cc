// The monitor's page against the simulated mission itself (check_mission_page.mjs):
// `flisp run config/missions/tunnel.yaml` on straight_one_person (real time,
// 0.5 m/s; DDS domain 134) with its monitor/web on a free port and a login, and a second
// monitor/web in a process of its own (monitor_web_gcs_process; a deployment
// of its own on the same domain, following the mission's clock without taking
// part in its lock-step, as a ground station on another host would). The
// script checks the drawing, the pause, three clients, the alarm of a frozen
// vehicle process and the planner's pace once the ground station is killed;
// this test then checks the mission is still running and that it logged the
// follower's pause and resume.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "components/monitor_web/password_hash.h"
#include "tests/support/child_process.h"

using namespace std::chrono_literals;

namespace {

constexpr int kDomain = 134;

std::string gcs_deployment(const std::string& port_file) {
  return "name: monitor_web_mission_gcs\ndomain_id: " + std::to_string(kDomain) +
         "\nclock: {mode: simulated, topic: flisp/clock}\ntransport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: gcs\n    components:\n"
         "      - name: monitor\n        type: monitor/web\n"
         "        params:\n"
         "          http: {port: 0, port_file: '" + port_file + "'}\n"
         "          topics: ['path:ugv/path', 'detections:ugv/detections']\n"
         "          page: {cloud: os/points, ugv_pose: sim/ugv/ground_truth, uav_pose: sim/uav/ground_truth,\n"
         "                 ugv_path: ugv/path, uav_path: uav/path, planner_status: ugv/status,\n"
         "                 progress: sim/ugv/progress, ugv_detections: ugv/detections,\n"
         "                 uav_detections: uav/detections}\n";
}

uint16_t port_in(const std::string& file, std::chrono::milliseconds timeout) {
  uint16_t port = 0;
  flisp::test::wait_until([&] {
    std::ifstream in(file);
    return static_cast<bool>(in >> port) && port != 0;
  }, timeout);
  return port;
}

std::string node_dir() {
  const std::string dir = flisp::test::source_path("tests/node");
  for (const char* package : {"playwright-core", "pngjs"}) {
    if (!std::filesystem::is_directory(dir + "/node_modules/" + package)) {
      FAIL("the browser test's packages are not installed (" << package
                                                               << "): run `npm ci --prefix tests/node` in the source tree");
    }
  }
  if (!std::filesystem::exists("/usr/bin/chromium")) FAIL("Debian's chromium is not installed (/usr/bin/chromium)");
  return dir;
}

}  // namespace

TEST_CASE("the page against the simulated mission: drawn, paused from the page, alarms, the vehicle outlives the monitor") {
  const std::string node = node_dir();
  flisp::test::clean_dds_shared_memory();
  const std::string dir = flisp::test::make_temp_dir("monitor-web-mission");
  const std::string password = "mission page password";
  flisp::test::write_file(dir + "/password_hash", flisp::monitor_web::make_password_hash(password, 1000) + "\n");
  flisp::test::ChildProcess mission(
      {flisp::test::flisp_program(), "run", flisp::test::source_path("config/missions/tunnel.yaml"), "--world",
       flisp::test::source_path("config/worlds/straight_one_person.yaml"), "--domain", std::to_string(kDomain),
       // In real time at half speed: the person comes into view after ~20 s, the
       // end of the tunnel after ~200 s, well after the script is done.
       "--realtime", "--speed", "0.5", "--summary", dir + "/summary.json", "--duration", "600",
       "--monitor_port", "0", "--monitor_port_file",
       dir + "/mission_port", "--monitor_password_file", dir + "/password_hash"});
  const uint16_t mission_port = port_in(dir + "/mission_port", 60s);
  INFO(mission.output());
  REQUIRE(mission_port != 0);

  flisp::test::write_file(dir + "/gcs.yaml", gcs_deployment(dir + "/gcs_port"));
  flisp::test::ChildProcess gcs({MONITOR_WEB_GCS_PROCESS, dir + "/gcs.yaml", "gcs"});
  const uint16_t gcs_port = port_in(dir + "/gcs_port", 30s);
  INFO(gcs.output());
  REQUIRE(gcs_port != 0);

  const std::string screenshot = dir + "/mission_page.png";
  flisp::test::ChildProcess browser(
      {"/usr/bin/node", flisp::test::source_path("tests/monitor_web/check_mission_page.mjs"),
       "http://127.0.0.1:" + std::to_string(mission_port) + "/", "http://127.0.0.1:" + std::to_string(gcs_port) + "/",
       node, std::to_string(mission.pid()), std::to_string(gcs.pid()), screenshot},
      {"MONITOR_PASSWORD=" + password});
  const int status = browser.wait_exit(std::chrono::minutes(12));
  std::printf("check_mission_page.mjs printed:\n%s", browser.output().c_str());  // its figures, in ctest -V
  INFO("check_mission_page.mjs printed:\n" << browser.output());
  INFO("the mission printed (last 4000 characters):\n"
       << mission.output().substr(mission.output().size() > 4000 ? mission.output().size() - 4000 : 0));
  REQUIRE(status == 0);
  CHECK_THAT(browser.output(), Catch::Contains("{\"ok\":true}"));
  CHECK(std::filesystem::file_size(screenshot) > 10000);

  // The ground station is gone; the mission runs on, and its follower said what it did.
  CHECK(gcs.wait_exit(10s) == 128 + SIGKILL);
  CHECK(mission.running());
  CHECK(mission.count_matches("paused by monitor:alice") == 1);
  CHECK(mission.count_matches("resumed by monitor:alice") == 1);
  mission.send_signal(SIGTERM);
  CHECK(mission.wait_exit(30s) == 0);
}

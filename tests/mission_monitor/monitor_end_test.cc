// mission/monitor ends its process on its own, and `flisp run` and `flisp
// launch` exit with its status: a tiny deployment (the clock and the monitor,
// nothing to watch) whose monitor ends it after 2 s of simulated time (81).
// Launch does not restart the finished process; with --stop-on-finish it
// stops the other one. DDS domains 165-167.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "core/json_reader.h"
#include "tests/support/child_process.h"

namespace {

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The clock (10x real time) and the monitor; with `idle`, a second process that
// would run forever.
std::string tiny_deployment(const std::string& dir, int domain, bool idle) {
  const std::string file = dir + "/tiny.yaml";
  std::string yaml =
      "name: monitor_end\n"
      "domain_id: " + std::to_string(domain) + "\n"
      "clock: {mode: simulated}\n"
      "transport: {interfaces: [127.0.0.1]}\n"
      "processes:\n"
      "  - name: mission\n"
      "    components:\n"
      "      - name: clock\n"
      "        type: core/sim_clock\n"
      "        params: {step_s: 0.01, real_time_factor: 10}\n"
      "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n"
      "      - name: monitor\n"
      "        type: mission/monitor\n"
      "        params:\n"
      "          world: " + flisp::test::source_path("config/worlds/straight.yaml") + "\n"
      "          summary: {path: " + dir + "/summary.json}\n"
      "          end: {max_duration_s: 2, stall_timeout_s: 1000}\n"
      "        remap: {health: flisp/health}\n";
  if (idle) {
    yaml +=
        "  - name: idle\n"
        "    components:\n"
        "      - {name: source, type: demo/synthetic_cloud_source, params: {rate_hz: 1, rows: 2, "
        "columns: 8}}\n";
  }
  yaml +=
      "external_topics: [progress, ugv_truth, uav_truth, ugv_status, uav_status, ugv_path, "
      "uav_path, ugv_setpoint, uav_setpoint, ugv_collision, uav_collision, flisp/health]\n";
  flisp::test::write_file(file, yaml);
  return file;
}

void check_summary(const std::string& dir) {
  const flisp::core::JsonNode summary = flisp::core::parse_json(read_file(dir + "/summary.json"));
  CHECK(summary.at("outcome.reason").text == "max_duration");
  CHECK(summary.at("outcome.exit_status").number == 81);
  CHECK(summary.at("world.name").text == "straight");
  CHECK(summary.at("duration.sim_s").number == Approx(2.0).margin(0.15));
  CHECK(summary.at("planners.ugv.cycles").number == 0);
}

}  // namespace

TEST_CASE("flisp run exits with the status the monitor ended the process with") {
  const std::string dir = flisp::test::make_temp_dir("monitor-run");
  ChildProcess run({flisp::test::flisp_program(), "run", tiny_deployment(dir, 165, false)});
  const int status = run.wait_exit(120s);
  INFO(run.output());
  CHECK(status == 81);
  CHECK(run.output().find("ends the process: the mission ran for its maximum of 2.0 s of "
                          "simulated time, no progress report arrived (exit status 81)") !=
        std::string::npos);
  CHECK(run.output().find("mission summary, world 'straight': max_duration") != std::string::npos);
  check_summary(dir);
}

TEST_CASE("flisp launch leaves a finished process done and exits with its status") {
  const std::string dir = flisp::test::make_temp_dir("monitor-launch");
  ChildProcess launch({flisp::test::flisp_program(), "launch", tiny_deployment(dir, 166, false)});
  const int status = launch.wait_exit(120s);
  const std::string output = launch.output();
  INFO(output);
  CHECK(status == 81);
  CHECK(output.find("[launch] process 'mission' finished: exited with status 81 (ended by a "
                    "component, failed)") != std::string::npos);
  CHECK(output.find("restarting") == std::string::npos);
  CHECK(output.find("[launch] started process 'mission'") ==
        output.rfind("[launch] started process 'mission'"));  // started once
  check_summary(dir);
}

TEST_CASE("flisp launch --stop-on-finish stops the other processes when one finishes") {
  const std::string dir = flisp::test::make_temp_dir("monitor-launch-stop");
  ChildProcess launch({flisp::test::flisp_program(), "launch", tiny_deployment(dir, 167, true),
                       "--stop-on-finish"});
  const int status = launch.wait_exit(120s);
  const std::string output = launch.output();
  INFO(output);
  CHECK(status == 81);
  CHECK(output.find("[launch] process 'mission' finished: exited with status 81 (ended by a "
                    "component, failed); stopping the others") != std::string::npos);
  CHECK(output.find("[launch] process 'idle' stopped: exited with status 0") != std::string::npos);
  CHECK(output.find("restarting") == std::string::npos);
  check_summary(dir);
}

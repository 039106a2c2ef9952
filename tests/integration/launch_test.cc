// `flisp launch` on a two-process deployment: prefixed output, restart of a
// SIGKILLed process, clean shutdown on SIGTERM without leftover processes or
// Fast DDS shared-memory files.
#include <signal.h>
#include <sys/types.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "core/supervisor/shm_leftovers.h"
#include "tests/support/child_process.h"

namespace flisp::test {
namespace {

using namespace std::chrono_literals;

// Its own domain id; UDP on loopback only.
constexpr const char* kDeployment = R"(name: launch_test
domain_id: 150
transport: {interfaces: [127.0.0.1]}
processes:
  - name: producer
    components:
      - {name: source, type: demo/synthetic_cloud_source, params: {rate_hz: 20, rows: 16, columns: 256}}
  - name: consumer
    components:
      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 0.5}, remap: {cloud: cloud}}
)";

// A monitor report with a non-zero count, as launch forwards it.
const std::regex kReport(
    R"(\[consumer\] \w+ \[consumer/monitor\] clouds: [1-9][0-9]* in the last period)",
    std::regex::icase);

/// Pids from "[launch] started process 'NAME' (pid N" lines, in order.
std::vector<pid_t> started_pids(const std::string& output, const std::string& name) {
  const std::regex started("\\[launch\\] started process '" + name + "' \\(pid ([0-9]+)");
  std::vector<pid_t> pids;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), started);
       it != std::sregex_iterator(); ++it) {
    pids.push_back(static_cast<pid_t>(std::stol((*it)[1].str())));
  }
  return pids;
}

/// True when `pid` no longer exists (or is a zombie nobody reaped).
bool process_gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  return close == std::string::npos || line.substr(close + 2, 1) == "Z";
}

void remember_shm_files(pid_t pid, std::set<std::string>* files) {
  for (const std::string& name : core::supervisor::dds_shm_files_used_by(pid)) files->insert(name);
}

TEST_CASE("launch restarts a killed process and stops everything cleanly on SIGTERM") {
  const std::string dir = make_temp_dir("flisp-launch");
  const std::string file = dir + "/launch_test.yaml";
  write_file(file, kDeployment);
  ChildProcess launch({flisp_program(), "launch", file, "--stop-timeout", "10"});
  // Waits for `pattern`; on timeout fails with what launch printed.
  auto require_output = [&launch](const std::string& pattern, std::chrono::seconds timeout) {
    if (!launch.wait_for_output(pattern, timeout)) {
      FAIL("no match for '" << pattern << "' within " << timeout.count() << " s; launch printed:\n"
                            << launch.output());
    }
  };

  // Both processes start and data flows from producer to consumer.
  require_output("started process 'producer' \\(pid [0-9]+", 30s);
  require_output("started process 'consumer' \\(pid [0-9]+", 30s);
  const pid_t producer = started_pids(launch.output(), "producer").at(0);
  const pid_t first_consumer = started_pids(launch.output(), "consumer").at(0);
  require_output(R"(\[consumer\] \w+ \[consumer/monitor\] clouds: [1-9][0-9]* in the last period)",
                 60s);
  std::set<std::string> shm_files;
  remember_shm_files(producer, &shm_files);
  remember_shm_files(first_consumer, &shm_files);
  CHECK_FALSE(shm_files.empty());  // shared memory is on by default

  // SIGKILL the consumer: launch says why and restarts it, and data flows again.
  REQUIRE(kill(first_consumer, SIGKILL) == 0);
  require_output(
      "process 'consumer' was killed by signal 9 \\(SIGKILL\\); "
      "restarting in 0\\.5 s \\(restart 1\\)",
      30s);
  require_output("started process 'consumer' \\(pid [0-9]+, restart 1\\)", 30s);
  const std::vector<pid_t> consumers = started_pids(launch.output(), "consumer");
  REQUIRE(consumers.size() == 2);
  const pid_t second_consumer = consumers[1];
  CHECK(second_consumer != first_consumer);
  CHECK(process_gone(first_consumer));
  const bool reports_again = wait_until(
      [&] {
        const std::string output = launch.output();
        const std::string after_restart = output.substr(output.find("(restart 1)"));
        return std::regex_search(after_restart, kReport);
      },
      60s);
  if (!reports_again) FAIL("no report after the restart; launch printed:\n" << launch.output());
  remember_shm_files(producer, &shm_files);
  remember_shm_files(second_consumer, &shm_files);
  CHECK(started_pids(launch.output(), "producer").size() == 1);  // untouched

  // SIGTERM: every process stops within the stop timeout, launch exits 0.
  launch.send_signal(SIGTERM);
  const int status = launch.wait_exit(20s);
  INFO("launch printed:\n" << launch.output());
  CHECK(status == 0);
  CHECK(launch.count_matches("\\[launch\\] process '(producer|consumer)' stopped: exited with "
                             "status 0") == 2);
  CHECK(launch.output().find("sending SIGKILL") == std::string::npos);
  CHECK(launch.output().find("[launch] all processes stopped") != std::string::npos);
  for (const pid_t pid : {producer, first_consumer, second_consumer}) {
    INFO("pid " << pid);
    CHECK(process_gone(pid));
  }
  // Nothing that any of them had open or mapped is left in /dev/shm, including
  // what the SIGKILLed consumer could not remove itself.
  for (const std::string& name : shm_files) {
    INFO("/dev/shm/" << name);
    CHECK_FALSE(std::filesystem::exists("/dev/shm/" + name));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("launch names the hosts when asked for an unknown one") {
  const std::string dir = make_temp_dir("flisp-launch");
  const std::string file = dir + "/launch_test.yaml";
  write_file(file, kDeployment);
  ChildProcess launch({flisp_program(), "launch", file, "--host", "nowhere"});
  CHECK(launch.wait_exit(30s) == 2);
  CHECK_THAT(launch.output(), Catch::Contains("'nowhere' is not a host of deployment "
                                              "'launch_test'; hosts: localhost"));
  CHECK(launch.output().find("started process") == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("launch passes the deployment's arguments on to every process") {
  const std::string dir = make_temp_dir("flisp-launch");
  const std::string file = dir + "/arguments.yaml";
  write_file(file, R"(name: launch_arguments
domain_id: 151
arguments:
  rate: {default: "2", help: scans per second}
  width: {default: narrow, choices: {narrow: 16, wide: 256}}
transport: {interfaces: [127.0.0.1]}
processes:
  - name: producer
    components:
      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: "${rate}", rows: 4, columns: "${width}"}, remap: {cloud: arguments/points}}
  - name: consumer
    components:
      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 1.0}, remap: {cloud: arguments/points}}
)");
  ChildProcess launch({flisp_program(), "launch", file, "--rate", "20", "--wide"});
  // The producer scans 4 x 256 at 20 Hz (the defaults would give 4 x 16 at 2 Hz).
  REQUIRE(launch.wait_for_output(R"(clouds: (1[6-9]|2[0-4]) in the last period, [0-9]+ in all; last 4x256)",
                                 30s));
  launch.send_signal(SIGTERM);
  CHECK(launch.wait_exit(30s) == 0);
  ChildProcess wrong({flisp_program(), "launch", file, "--speed", "3"});
  CHECK(wrong.wait_exit(30s) == 1);
  CHECK_THAT(wrong.output(), Catch::Contains("unknown option --speed; this deployment takes --rate, "
                                             "--width, --narrow, --wide"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("launch --help documents every option") {
  ChildProcess launch({flisp_program(), "launch", "--help"});
  CHECK(launch.wait_exit(30s) == 0);
  for (const char* option : {"--host", "--max-restarts", "--no-restart", "--stop-timeout"}) {
    CHECK_THAT(launch.output(), Catch::Contains(option));
  }
}

}  // namespace
}  // namespace flisp::test

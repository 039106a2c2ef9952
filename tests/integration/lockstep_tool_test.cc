// A lock-step deployment watched with `flisp topic hz` keeps stepping at its
// pace and stops on SIGTERM. The tool's reader is not a process of the
// deployment and never acknowledges a tick; before the fix every sample sent
// to it counted as in flight, so the clock waited ack_timeout_s (here 600 s)
// for each later step. DDS domain 171.
#include <catch2/catch.hpp>

#include <signal.h>

#include <filesystem>
#include <regex>
#include <string>

#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
// 100 steps per second at real-time pace, a cloud every step.
const char* kDeployment = R"(
name: lockstep_tool
domain_id: 171
transport: {interfaces: [127.0.0.1]}
clock: {mode: lockstep}
processes:
  - name: sim
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.01, real_time_factor: 1, ack_timeout_s: 600, lockstep_processes: [sim]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: 100, rows: 4, columns: 16},
         remap: {cloud: lidar/points}}
)";
}  // namespace

TEST_CASE("a lock-step process watched by flisp topic hz keeps its pace and stops on SIGTERM") {
  const std::string dir = flisp::test::make_temp_dir("flisp-lockstep-tool");
  const std::string file = dir + "/lockstep_tool.yaml";
  flisp::test::write_file(file, kDeployment);
  const std::string flisp = flisp::test::flisp_program();

  ChildProcess run({flisp, "run", file});
  REQUIRE(run.wait_for_output("started 2 component", 60s));
  ChildProcess hz({flisp, "topic", "hz", "lidar/points", "--deployment", file});
  // hz reports once a second over the last 10 s; a stalled clock would leave
  // it at "no new messages" after its first sample.
  const bool reports = flisp::test::wait_until(
      [&] { return hz.count_matches(R"(average rate: [0-9.]+ Hz)") >= 4; }, 60s);
  INFO("flisp topic hz printed:\n" << hz.output() << "\nflisp run printed:\n" << run.output());
  REQUIRE(reports);
  const std::string hz_output = hz.output();
  const std::regex rate(R"(average rate: ([0-9.]+) Hz)");
  double last_rate_hz = 0.0;
  for (auto it = std::sregex_iterator(hz_output.begin(), hz_output.end(), rate);
       it != std::sregex_iterator(); ++it) {
    last_rate_hz = std::stod((*it)[1]);
  }
  CHECK(last_rate_hz > 20.0);  // 100 Hz unless the machine is very busy
  CHECK(run.count_matches("forced") == 0);

  run.send_signal(SIGTERM);
  CHECK(run.wait_exit(30s) == 0);
  hz.send_signal(SIGTERM);
  CHECK(hz.wait_exit(30s) == 0);
  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

// `flisp run` gets SIGTERM again and again while it stops (a user pressing
// Ctrl-C twice, a supervisor and a shell both signalling): it still deletes
// its participant and exits 0. Before the fix the signal thread called into
// the Process after it was destroyed: a heap-use-after-free that AddressSanitizer
// reports every time here, and that silently corrupts the heap otherwise.
// DDS domain 142.
#include <catch2/catch.hpp>

#include <signal.h>

#include <string>
#include <thread>

#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
// One running process, and many idle ones that make the deployment (destroyed
// last, after the process) slow enough to destroy that signals arrive then.
std::string storm_deployment() {
  std::string text =
      "name: signal_storm\n"
      "domain_id: 142\n"
      "transport: {interfaces: [127.0.0.1]}\n"
      "processes:\n"
      "  - name: main\n"
      "    components:\n"
      "      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: 50, rows: 4, "
      "columns: 16}}\n";
  for (int i = 0; i < 2000; ++i) {
    const std::string n = std::to_string(i);
    text += "  - name: idle" + n + "\n    components:\n      - {name: monitor" + n +
            ", type: demo/cloud_monitor, remap: {cloud: idle/topic/" + n + "}}\n";
  }
  return text;
}
}  // namespace

TEST_CASE("flisp run exits 0 when signalled again and again while it stops") {
  const std::string dir = flisp::test::make_temp_dir("flisp-signal-storm");
  const std::string file = dir + "/storm.yaml";
  flisp::test::write_file(file, storm_deployment());
  for (int round = 0; round < 3; ++round) {
    INFO("round " << round);
    ChildProcess run({flisp::test::flisp_program(), "run", file, "--process", "main"});
    REQUIRE(run.wait_for_output("started 1 component", 60s));
    int sent = 0;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (run.running() && std::chrono::steady_clock::now() < deadline) {
      run.send_signal(sent % 2 == 0 ? SIGTERM : SIGINT);
      ++sent;
      std::this_thread::sleep_for(100us);
    }
    INFO(run.output());
    CHECK(sent > 1);
    CHECK(run.wait_exit(30s) == 0);
  }
}

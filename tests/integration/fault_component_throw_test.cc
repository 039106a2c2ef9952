// A component throws inside a launched deployment: the runtime catches it, the
// process reports it (a FATAL log record and a FAILED health sample naming the
// component, the handler and the exception) and exits with status 70, and
// `flisp launch`'s supervisor restarts the process with all its components,
// after which data flows again. The deployment runs under fault_flisp
// (fault_flisp_main.cc: flisp's run and launch with the test-only
// test/fault_relay, which throws on its 120th cloud, once: 6 s in, time for
// this test's DDS observer to discover the processes). Prints the time to
// recovery. DDS domain 221.
#include <catch2/catch.hpp>

#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <regex>
#include <cstdio>
#include <algorithm>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/runtime/dds_domain.h"
#include "flisp/msg/health.h"
#include "flisp/msg/log.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"
#include "tests/support/loopback_transport.h"

namespace flisp::test {
namespace {

using namespace std::chrono_literals;
using SteadyTime = std::chrono::steady_clock::time_point;

constexpr int kDomain = 221;

std::string deployment(const std::string& once_file) {
  return R"(name: fault_throw
domain_id: 221
transport: {interfaces: [127.0.0.1]}
processes:
  - name: producer
    components:
      - {name: source, type: demo/synthetic_cloud_source, params: {rate_hz: 20, rows: 4, columns: 64}, remap: {cloud: fault/points}}
  - name: worker
    components:
      - {name: relay, type: test/fault_relay, params: {throw_on_message: 120, once_file: ")" +
         once_file + R"("}, remap: {in: fault/points, out: fault/relayed}}
      - {name: local_monitor, type: demo/cloud_monitor, params: {report_period_s: 0.5}, remap: {cloud: fault/points}}
)";
}

std::string fault_flisp() {
  const char* build = std::getenv("FLISP_BUILD_DIR");
  REQUIRE(build != nullptr);
  return std::string(build) + "/tests/integration/fault_flisp";
}

// What the test hears on the domain: relayed clouds (arrival times) and the
// health and log samples about the relay.
struct Observed {
  std::mutex mutex;
  std::vector<SteadyTime> relayed;
  std::optional<SteadyTime> failed_at;  // the first FAILED health sample
  msg::ComponentHealth failed;
  std::vector<msg::LogRecord> fatal;
};

TEST_CASE("a component that throws is reported, its process restarted, and data flows again",
          "[fault]") {
  const std::string dir = make_temp_dir("flisp-fault-throw");
  const std::string file = dir + "/fault_throw.yaml";
  write_file(file, deployment(dir + "/thrown"));

  Observed seen;
  core::runtime::DdsDomain observer(kDomain, loopback_transport(), "fault_test_observer",
                                    "process=fault_test_observer");
  const core::QoS reliable{core::Reliability::kReliable, core::Durability::kVolatile, 64,
                           core::WhenBusy::kQueue};
  auto relayed = observer.create_reader(
      "fault/relayed", core::type_info<msg::PointCloud>(),
      core::QoS{core::Reliability::kBestEffort, core::Durability::kVolatile, 8, core::WhenBusy::kQueue},
      [&](const core::ErasedMessage&) {
        std::lock_guard<std::mutex> lock(seen.mutex);
        seen.relayed.push_back(std::chrono::steady_clock::now());
      });
  auto health = observer.create_reader(
      "flisp/health", core::type_info<msg::ComponentHealth>(), reliable,
      [&](const core::ErasedMessage& m) {
        const auto& h = *std::static_pointer_cast<const msg::ComponentHealth>(m);
        std::lock_guard<std::mutex> lock(seen.mutex);
        if (h.state() == msg::COMPONENT_FAILED && !seen.failed_at) {
          seen.failed_at = std::chrono::steady_clock::now();
          seen.failed = h;
        }
      });
  auto log = observer.create_reader(
      "flisp/log", core::type_info<msg::LogRecord>(), reliable, [&](const core::ErasedMessage& m) {
        const auto& record = *std::static_pointer_cast<const msg::LogRecord>(m);
        std::lock_guard<std::mutex> lock(seen.mutex);
        if (record.level() == msg::LOG_FATAL) seen.fatal.push_back(record);
      });

  ChildProcess launch({fault_flisp(), "launch", file, "--stop-timeout", "10"});
  auto require_output = [&launch](const std::string& pattern, std::chrono::seconds timeout) {
    if (!launch.wait_for_output(pattern, timeout)) {
      FAIL("no match for '" << pattern << "' within " << timeout.count()
                            << " s; launch printed:\n" << launch.output());
    }
  };

  // Data flows through the relay, then it throws on its 120th cloud (6 s in).
  require_output(R"(\[launch\] process 'worker' exited with status 70 \(component failed\); )"
                 R"(restarting in 0\.5 s \(restart 1\))",
                 90s);
  // The process's own report, as launch forwards it.
  require_output(R"(\[worker\] .*component 'relay' \(test/fault_relay\) failed: input 'in' )"
                 R"(\(topic 'fault/points'\) handler threw std::runtime_error: injected fault )"
                 R"(on message 120; the process stops with exit status 70)",
                 10s);
  require_output(R"(started process 'worker' \(pid [0-9]+, restart 1\))", 30s);
  // Both of the worker's components run again: the co-hosted monitor reports,
  // and the relay relays.
  const bool monitor_again = wait_until(
      [&] {
        const std::string output = launch.output();
        const std::string after = output.substr(output.find("(restart 1)"));
        return after.find("[worker/local_monitor] clouds: ") != std::string::npos &&
               std::regex_search(after, std::regex(R"(local_monitor\] clouds: [1-9])"));
      },
      60s);
  CHECK(monitor_again);
  const SteadyTime restarted = std::chrono::steady_clock::now();
  const bool flows_again = wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(seen.mutex);
        return std::count_if(seen.relayed.begin(), seen.relayed.end(),
                             [&](SteadyTime t) { return t > restarted; }) >= 10;
      },
      90s);
  INFO("launch printed:\n" << launch.output());
  {
    std::lock_guard<std::mutex> lock(seen.mutex);
    INFO("FAILED health sample seen: " << (seen.failed_at ? "yes" : "no") << "; clouds relayed: "
                                       << seen.relayed.size());
    REQUIRE(flows_again);
    REQUIRE(seen.failed_at);
  }

  {
    std::lock_guard<std::mutex> lock(seen.mutex);
    // The FAILED health sample names the component and what it threw.
    CHECK(seen.failed.component_name() == "relay");
    CHECK(seen.failed.component_type() == "test/fault_relay");
    CHECK(seen.failed.process() == "worker");
    CHECK(seen.failed.message() ==
          "input 'in' (topic 'fault/points') handler threw std::runtime_error: injected fault on "
          "message 120");
    REQUIRE_FALSE(seen.fatal.empty());
    CHECK(seen.fatal.front().component_name() == "relay");
    CHECK_THAT(seen.fatal.front().text(), Catch::Contains("injected fault on message 120"));
    // Recovery: from the FAILED report to the first cloud relayed by the new process.
    const auto last_before = std::find_if(seen.relayed.rbegin(), seen.relayed.rend(),
                                          [&](SteadyTime t) { return t <= *seen.failed_at; });
    const auto first_after = std::find_if(seen.relayed.begin(), seen.relayed.end(),
                                          [&](SteadyTime t) { return t > *seen.failed_at; });
    REQUIRE(last_before != seen.relayed.rend());
    const double gap_s = std::chrono::duration<double>(*first_after - *last_before).count();
    const double recovery_s = std::chrono::duration<double>(*first_after - *seen.failed_at).count();
    std::printf("component throw: time to recovery %.2f s (FAILED report -> first relayed cloud of "
                "the restarted process; launch's backoff 0.5 s of it), data gap %.2f s\n",
                recovery_s, gap_s);
    CHECK(recovery_s < 10.0);
  }
  // It threw once (once_file): one restart, then it keeps running.
  CHECK(launch.count_matches(R"(started process 'worker' \(pid [0-9]+, restart)") == 1);
  launch.send_signal(SIGTERM);
  CHECK(launch.wait_exit(30s) == 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flisp::test

// Clock skew between hosts (core/runtime/clock_skew.h): the estimate from
// source timestamps and arrival times, and two processes of a deployment whose
// clocks differ by 3 s (FLISP_TEST_CLOCK_OFFSET_S, test only): each finds the
// other's offset with its sign. DDS domain 209.
#include <catch2/catch.hpp>

#include <stdlib.h>

#include <chrono>
#include <string>

#include "core/deployment.h"
#include "core/runtime/clock_skew.h"
#include "core/runtime/process.h"
#include "core/runtime/process_clock.h"
#include "tests/support/child_process.h"

namespace flisp::core::runtime {
namespace {

constexpr TimeNs kSecond = 1000000000;

TEST_CASE("the skew is the largest source-minus-arrival difference, judged once samples span time",
          "[clock_skew]") {
  ClockSkewMonitor monitor({0.5, 5, 0.5});
  // 3 s ahead, delays of 10 to 300 ms; the first sample alone is not judged.
  CHECK_FALSE(monitor.observe("gcs", 100 * kSecond + 3 * kSecond, 100 * kSecond + kSecond / 10));
  CHECK(monitor.estimates().empty());
  const auto change =
      monitor.observe("gcs", 101 * kSecond + 3 * kSecond, 101 * kSecond + kSecond / 100);
  REQUIRE(change);
  CHECK(change->skewed);
  CHECK(change->source == "gcs");
  CHECK(change->skew_s == Approx(2.99));
  // Still skewed: no new change; a late sample does not lower the estimate.
  CHECK_FALSE(monitor.observe("gcs", 102 * kSecond + 3 * kSecond, 102 * kSecond + 3 * kSecond / 10));
  CHECK(monitor.estimates().at("gcs") == Approx(2.99));
}

TEST_CASE("a clock behind is negative, and a clock back in step is reported once", "[clock_skew]") {
  ClockSkewMonitor monitor({0.5, 2, 0.5});
  monitor.observe("ugv", 10 * kSecond - 2 * kSecond, 10 * kSecond);
  const auto behind = monitor.observe("ugv", 11 * kSecond - 2 * kSecond, 11 * kSecond);
  REQUIRE(behind);
  CHECK(behind->skew_s == Approx(-2.0));
  // Delays only lower the difference: one sample in step is enough.
  const auto again = monitor.observe("ugv", 12 * kSecond, 12 * kSecond + kSecond / 100);
  REQUIRE(again);
  CHECK_FALSE(again->skewed);
  CHECK(again->skew_s == Approx(0.0).margin(0.02));
  CHECK_FALSE(monitor.observe("ugv", 13 * kSecond, 13 * kSecond));
}

TEST_CASE("a burst of old samples (a writer's history) is not taken for skew", "[clock_skew]") {
  ClockSkewMonitor monitor({0.5, 5, 0.5});
  // Three samples 1 to 3 s old arrive at once, then live ones.
  for (int age = 3; age >= 1; --age) {
    CHECK_FALSE(monitor.observe("a", (50 - age) * kSecond, 50 * kSecond));
  }
  CHECK_FALSE(monitor.observe("a", 51 * kSecond, 51 * kSecond + kSecond / 100));
  REQUIRE(monitor.estimates().count("a") == 1);
  CHECK(monitor.estimates().at("a") == Approx(0.0).margin(0.02));
}

TEST_CASE("the test clock offset is read from the environment, and a bad one is refused",
          "[clock_skew]") {
  ::setenv(kTestClockOffsetVariable, "-2.5", 1);
  CHECK(test_clock_offset_from_environment() == -5 * kSecond / 2);
  ::setenv(kTestClockOffsetVariable, "3s", 1);
  CHECK_THROWS_WITH(test_clock_offset_from_environment(),
                    Catch::Contains("FLISP_TEST_CLOCK_OFFSET_S='3s' is not a number of seconds"));
  ::unsetenv(kTestClockOffsetVariable);
  CHECK(test_clock_offset_from_environment() == 0);
  const ProcessClock shifted(ClockMode::kLockstep, 3 * kSecond);
  const ProcessClock plain(ClockMode::kReal);
  CHECK(std::abs(shifted.system_now() - plain.now() - 3 * kSecond) < kSecond / 10);
  CHECK(shifted.now() == 0);  // simulated time is not shifted
}

TEST_CASE("two processes whose clocks differ by 3 s each find the other's offset", "[clock_skew]") {
  const Deployment deployment = parse_deployment(R"(
name: skew
domain_id: 209
transport: {interfaces: [127.0.0.1]}
hosts:
  - {name: ugv, address: 127.0.0.1}
  - {name: gcs, address: 127.0.0.1}
processes:
  - name: vehicle
    host: ugv
    components:
      - {name: vehicle_monitor, type: demo/cloud_monitor}
  - name: ground
    host: gcs
    components:
      - {name: ground_monitor, type: demo/cloud_monitor}
)", "skew.yaml");
  Process vehicle(deployment, "vehicle");
  ::setenv(kTestClockOffsetVariable, "3", 1);  // read when a process is created
  Process ground(deployment, "ground");
  ::unsetenv(kTestClockOffsetVariable);
  vehicle.start();
  ground.start();
  const auto skew_of = [](const Process& process, const std::string& other) -> std::optional<double> {
    for (const auto& [source, skew] : process.clock_skews()) {
      if (source.find("process '" + other + "'") == 0) return skew;
    }
    return std::nullopt;
  };
  REQUIRE(flisp::test::wait_until(
      [&] { return skew_of(vehicle, "ground") && skew_of(ground, "vehicle"); },
      std::chrono::seconds(30)));
  CHECK(*skew_of(vehicle, "ground") == Approx(3.0).margin(0.5));
  CHECK(*skew_of(ground, "vehicle") == Approx(-3.0).margin(0.5));
  ground.stop();
  vehicle.stop();
}

}  // namespace
}  // namespace flisp::core::runtime

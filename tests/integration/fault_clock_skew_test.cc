// The two hosts' clocks differ by seconds: two `flisp run` processes of one
// deployment, placed on hosts ugv and gcs, the gcs one with its clock 3 s
// ahead (FLISP_TEST_CLOCK_OFFSET_S=3, test only). Each process's runtime
// compares the other's health samples' source timestamps with its own clock
// and logs a warning naming the other process and host, the size and the
// direction of the skew. DDS domain 222.
#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "tests/support/child_process.h"

namespace flisp::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kDeployment = R"(name: fault_skew
domain_id: 222
transport: {interfaces: [127.0.0.1]}
hosts:
  - {name: ugv, address: 127.0.0.1}
  - {name: gcs, address: 127.0.0.1}
processes:
  - name: vehicle
    host: ugv
    components:
      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: 5, rows: 4, columns: 32}, remap: {cloud: skew/points}}
  - name: ground
    host: gcs
    components:
      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 1.0}, remap: {cloud: skew/points}}
)";

// fault_flisp's `run` is flisp's (fault_flisp_main.cc), without the components
// this test does not need.
std::string fault_flisp() {
  const char* build = std::getenv("FLISP_BUILD_DIR");
  REQUIRE(build != nullptr);
  return std::string(build) + "/tests/integration/fault_flisp";
}

// The skew a process reported about `other`, signed (+: the other is ahead).
double reported_skew(ChildProcess& process, const std::string& other, const std::string& host) {
  const std::string pattern = "warn \\[[a-z]+\\] clock skew: the clock of process '" + other +
                              "' on host '" + host +
                              "' \\(pid [0-9]+\\) is ([0-9.]+) s (ahead of|behind) this process's";
  if (!process.wait_for_output(pattern, 60s)) {
    FAIL("no clock-skew warning about '" << other << "' within 60 s; it printed:\n"
                                         << process.output());
  }
  const std::string output = process.output();
  std::smatch match;
  REQUIRE(std::regex_search(output, match, std::regex(pattern)));
  const double size = std::stod(match[1].str());
  return match[2].str() == "ahead of" ? size : -size;
}

TEST_CASE("hosts whose clocks differ by 3 s: both processes report the skew, sign and size",
          "[fault]") {
  const std::string dir = make_temp_dir("flisp-fault-skew");
  const std::string file = dir + "/fault_skew.yaml";
  write_file(file, kDeployment);
  ChildProcess vehicle({fault_flisp(), "run", file, "--process", "vehicle"});
  ChildProcess ground({fault_flisp(), "run", file, "--process", "ground"},
                      {"FLISP_TEST_CLOCK_OFFSET_S=3"});
  const double seen_by_vehicle = reported_skew(vehicle, "ground", "gcs");
  const double seen_by_ground = reported_skew(ground, "vehicle", "ugv");
  std::printf("clock skew: vehicle (ugv) sees ground (gcs) %+.2f s, ground sees vehicle %+.2f s "
              "(ground's clock shifted +3 s)\n",
              seen_by_vehicle, seen_by_ground);
  CHECK(seen_by_vehicle == Approx(3.0).margin(0.5));
  CHECK(seen_by_ground == Approx(-3.0).margin(0.5));
  CHECK_THAT(ground.output(), Catch::Contains("test only: FLISP_TEST_CLOCK_OFFSET_S shifts this "
                                              "process's system time by 3.0"));
  CHECK(vehicle.output().find("FLISP_TEST_CLOCK_OFFSET_S") == std::string::npos);
  // Data still flows: the skew is reported, not acted on.
  CHECK(ground.wait_for_output(R"(clouds: [1-9][0-9]* in the last period)", 30s));
  vehicle.send_signal(SIGTERM);
  ground.send_signal(SIGTERM);
  CHECK(vehicle.wait_exit(30s) == 0);
  CHECK(ground.wait_exit(30s) == 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flisp::test

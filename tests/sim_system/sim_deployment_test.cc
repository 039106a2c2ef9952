// config/deployments/sim.yaml as users run it: `flisp check` accepts it, and
// under `flisp launch` the simulated LiDAR's clouds flow at 10 Hz as
// `flisp topic hz` sees them, along with the IMU and the vehicles' ground
// truth. The copy the test runs differs only in its DDS domain (58); its
// world is given as an absolute --world, so it runs from any working directory.
// Every shipped deployment and mission passes `flisp check`.
#include <catch2/catch.hpp>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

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

// The repository's sim.yaml on domain 58 (its world is given by --world).
std::string test_copy_of_sim_yaml(const std::string& dir) {
  std::string yaml = read_file(flisp::test::source_path("config/deployments/sim.yaml"));
  REQUIRE(std::regex_search(yaml, std::regex("\ndomain_id: [0-9]+\n")));
  yaml = std::regex_replace(yaml, std::regex("\ndomain_id: [0-9]+\n"), "\ndomain_id: 58\n");
  const std::string file = dir + "/sim.yaml";
  flisp::test::write_file(file, yaml);
  return file;
}

// The shipped field-site world, absolute: tests do not run in the source tree.
std::string world_option() { return flisp::test::source_path("config/worlds/field_site.yaml"); }

double average_rate(const std::string& topic, const std::string& file) {
  ChildProcess hz({flisp::test::flisp_program(), "topic", "hz", topic, "--duration", "3",
                   "--deployment", file});
  REQUIRE(hz.wait_exit(30s) == 0);
  INFO("flisp topic hz " << topic << " printed:\n" << hz.output());
  std::smatch rate;
  const std::string output = hz.output();
  REQUIRE(std::regex_search(output, rate, std::regex(R"(average rate: ([0-9.]+) Hz)")));
  return std::stod(rate[1]);
}

}  // namespace

TEST_CASE("the simulator deployment runs and its LiDAR data flows") {
  const std::string dir = flisp::test::make_temp_dir("flisp-sim");
  const std::string file = test_copy_of_sim_yaml(dir);
  {
    ChildProcess check({flisp::test::flisp_program(), "check", file, "--world", world_option()});
    const int status = check.wait_exit(60s);
    INFO("flisp check printed:\n" << check.output());
    REQUIRE(status == 0);
  }
  ChildProcess launch({flisp::test::flisp_program(), "launch", file, "--world", world_option()});
  INFO("flisp launch printed:\n" << launch.output());
  REQUIRE(flisp::test::wait_until([&] { return launch.count_matches("started [0-9]+ component") >= 2; },
                                  60s));

  CHECK(average_rate("os/points", file) == Approx(10.0).margin(1.5));
  CHECK(average_rate("os/imu", file) >= 90.0);
  CHECK(average_rate("sim/ugv/ground_truth", file) >= 45.0);
  CHECK(average_rate("gimbal/image", file) == Approx(30.0).margin(4.0));

  launch.send_signal(SIGTERM);
  CHECK(launch.wait_exit(30s) == 0);
  std::filesystem::remove_all(dir);
  flisp::test::clean_dds_shared_memory();
}

TEST_CASE("every shipped deployment and mission passes flisp check") {
  std::vector<std::string> files;
  for (const char* folder : {"config/deployments", "config/missions"}) {
    for (const auto& entry : std::filesystem::directory_iterator(flisp::test::source_path(folder))) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
  }
  CHECK(files.size() >= 6);
  for (const std::string& file : files) {
    const std::string& relative = file;
    std::vector<std::string> argv{flisp::test::flisp_program(), "check", file};
    if (read_file(file).find("${world}") != std::string::npos) {
      argv.insert(argv.end(), {"--world", world_option()});
    }
    ChildProcess check(argv);
    const int status = check.wait_exit(60s);
    INFO(relative << ": flisp check printed:\n" << check.output());
    CHECK(status == 0);
  }
}

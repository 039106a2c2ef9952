// Swapping a component is a config change: the same consumer first receives
// the synthetic source's scans, then the clouds of a PCD file read by the
// PCD source, with no code change. DDS domains 162-163.
#include <catch2/catch.hpp>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
std::string deployment(int domain, const std::string& source) {
  return "name: swap\ndomain_id: " + std::to_string(domain) +
         "\ntransport: {interfaces: [127.0.0.1]}\nprocesses:\n"
         "  - name: sensor\n    components:\n      - " + source + "\n"
         "  - name: consumer\n    components:\n"
         "      - {name: monitor, type: demo/cloud_monitor, params: {report_period_s: 0.3}}\n";
}

std::string consumer_report(const std::string& yaml, const std::string& dir) {
  const std::string file = dir + "/swap.yaml";
  flisp::test::write_file(file, yaml);
  const std::string flisp = flisp::test::flisp_program();
  ChildProcess consumer({flisp, "run", file, "--process", "consumer"});
  ChildProcess sensor({flisp, "run", file, "--process", "sensor"});
  REQUIRE(consumer.wait_for_output(R"(clouds: [1-9]\d* in the last period)", 30s));
  return consumer.output();
}
}  // namespace

TEST_CASE("replacing the synthetic source by the PCD source changes only the config") {
  const std::string dir = flisp::test::make_temp_dir("flisp-swap");
  pcl::PointCloud<pcl::PointXYZI> points;
  for (int i = 0; i < 123; ++i) {
    points.push_back(pcl::PointXYZI(static_cast<float>(i), 1.0f, 2.0f, 0.5f));
  }
  REQUIRE(pcl::io::savePCDFileBinary(dir + "/scan.pcd", points) == 0);

  const std::string synthetic = consumer_report(
      deployment(162, "{name: lidar, type: demo/synthetic_cloud_source, params: {rows: 16, columns: 64, rate_hz: 20}}"),
      dir);
  CHECK_THAT(synthetic, Catch::Contains("last 16x64 with 1024 valid points"));

  const std::string from_file = consumer_report(
      deployment(163, "{name: lidar, type: demo/pcd_cloud_source, params: {file: " + dir +
                          "/scan.pcd, rate_hz: 20}}"),
      dir);
  CHECK_THAT(from_file, Catch::Contains("last 1x123 with 123 valid points"));
  flisp::test::clean_dds_shared_memory();
}

// `flisp plan` end to end: the built program on synthetic OS1-64 tunnel scans
// written by PCL's own writer in every encoding, on bad files, and on bad
// command lines. Exit statuses and messages as `flisp plan --help` documents.
#include <pcl/PCLPointCloud2.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/pcd_io/pcd_test_files.h"
#include "tests/support/child_process.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace {

using Catch::Contains;
using flisp::pcd::PcdEncoding;
using namespace std::chrono_literals;
namespace pcd_test = flisp::pcd::test;

struct Result {
  int status = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

const std::string& dir() {
  static const std::string path = flisp::test::make_temp_dir("flisp-plan");
  return path;
}

std::string shell_quote(const std::string& arg) {
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Runs `flisp plan ARGS` with stdout and stderr in files, so both are complete.
Result run_plan(const std::vector<std::string>& args) {
  std::string command = "exec " + shell_quote(flisp::test::flisp_program()) + " plan";
  for (const std::string& arg : args) command += " " + shell_quote(arg);
  command += " > " + dir() + "/stdout 2> " + dir() + "/stderr";
  flisp::test::ChildProcess child({"/bin/sh", "-c", command});
  Result result;
  result.status = child.wait_exit(120s);
  result.out = pcd_test::read_bytes(dir() + "/stdout");
  result.err = pcd_test::read_bytes(dir() + "/stderr");
  INFO("flisp plan exited " << result.status << "\nstdout:\n"
                            << result.out.substr(0, 2000) << "\nstderr:\n" << result.err);
  return result;
}

std::string imu_text(const Eigen::Vector3d& f) {
  char text[128];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", f.x(), f.y(), f.z());
  return text;
}

const flisp::ugv::test::TunnelScan& scan() {
  static const flisp::ugv::test::TunnelScan tunnel =
      flisp::ugv::test::make_tunnel_scan(flisp::ugv::test::TunnelScanSpec{});
  return tunnel;
}

std::string write_scan(const flisp::ugv::test::TunnelScan& s, PcdEncoding encoding,
                       const std::string& name) {
  const std::string path = dir() + "/" + name;
  pcd_test::write_with_pcl(path,
                           pcd_test::xyzi_cloud(s.xyzi, static_cast<std::uint32_t>(s.rows),
                                                static_cast<std::uint32_t>(s.cols)),
                           encoding);
  return path;
}

std::vector<Eigen::Vector3d> path_points(const std::string& json,
                                        const std::string& key = "ugv_path") {
  const std::size_t start = json.find("\"" + key + "\": [");
  const std::size_t end = json.find("\n  ]", start);
  REQUIRE(start != std::string::npos);
  const std::string block = json.substr(start, end == std::string::npos ? 0 : end - start);
  static const std::regex point(R"(\[(-?[0-9.eE+-]+), (-?[0-9.eE+-]+), (-?[0-9.eE+-]+)\])");
  std::vector<Eigen::Vector3d> points;
  for (auto it = std::sregex_iterator(block.begin(), block.end(), point);
       it != std::sregex_iterator(); ++it) {
    points.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
  }
  return points;
}

void check_tunnel_plan(const std::string& json) {
  CHECK_THAT(json, Contains("\"status\": \"ok\""));
  for (const char* key : {"\"reason\": \"", "\"timing_ms\": {\"input\": ",
                          "\"total\": ", "\"attitude\": {\"roll_rad\": ", "\"yaw_rad\": ",
                          "\"tunnel_diameter_m\": ", "\"step_m\": ", "\"shape\": \"straight\"",
                          "\"outliers_corrected\": ", "\"floor\": ", "\"obstacle_points\": ",
                          "\"avoided\": [", "\"points_pruned\": ", "\"view_reach_m\": ",
                          "\"input\": {", "\"encoding\": ", "\"organized\": "}) {
    CHECK_THAT(json, Contains(key));
  }
  CHECK(json.rfind("{\n", 0) == 0);
  CHECK(json.size() > 2);
  CHECK(json.substr(json.size() - 2) == "}\n");
  const std::vector<Eigen::Vector3d> path = path_points(json);
  REQUIRE(path.size() >= 2);  // collinear points are pruned: a straight path may be 2
  CHECK(path.front().x() < 2.0);
  CHECK(path.back().x() == Approx(49.5).margin(1.5));
  static const std::regex length(R"("path_length_m": ([0-9.]+))");
  std::smatch match;
  REQUIRE(std::regex_search(json, match, length));
  CHECK(std::stod(match[1]) == Approx(49.5).margin(1.5));
  // A level LiDAR centred in the tunnel, 1.2 m above the floor.
  for (const Eigen::Vector3d& p : path) {
    CHECK(p.y() == Approx(0.0).margin(0.05));
    CHECK(p.z() == Approx(-1.2).margin(0.05));
  }
}

TEST_CASE("a tunnel scan in every PCD encoding gives the ~50 m path along the floor", "[plan]") {
  for (const PcdEncoding encoding : {PcdEncoding::ascii, PcdEncoding::binary,
                                     PcdEncoding::binary_compressed}) {
    INFO(to_string(encoding));
    const std::string cloud = write_scan(scan(), encoding, "scan.pcd");
    const std::string json_file = dir() + "/plan.json";
    std::remove(json_file.c_str());
    const Result r = run_plan(
        {"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2()), "--json", json_file});
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Contains("ok: ") && Contains("path points over"));
    const std::string json = pcd_test::read_bytes(json_file);
    check_tunnel_plan(json);
    CHECK_THAT(json, Contains(std::string("\"encoding\": \"") + to_string(encoding) + "\""));
    CHECK_THAT(json, Contains("\"rows\": 64"));
    CHECK_THAT(json, Contains("\"cols\": 1024"));
  }
}

TEST_CASE("without --json the JSON goes to stdout; an unorganized scan plans too", "[plan]") {
  const std::string cloud =
      write_scan(flisp::ugv::test::unorganized(scan(), 3), PcdEncoding::binary, "flat.pcd");
  const Result r = run_plan({"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2())});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  check_tunnel_plan(r.out);
  CHECK_THAT(r.out, Contains("\"organized\": false"));
}

TEST_CASE("uav_path: the UAV's waypoints 5 m above the floor over the UGV path", "[plan]") {
  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "uav.pcd");
  const Result r = run_plan({"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2())});
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("\"uav\": {\n    \"status\": \"ok\""));
  for (const char* key : {"\"corridor_points\": ", "\"gate\": {\"lintel_points\": ",
                          "\"optimizer\": {\"sweeps\": ", "\"min_clearance_m\": ",
                          "\"uav_params\": null"}) {
    CHECK_THAT(r.out, Contains(key));
  }
  const std::vector<Eigen::Vector3d> ugv = path_points(r.out);
  const std::vector<Eigen::Vector3d> uav = path_points(r.out, "uav_path");
  REQUIRE(ugv.size() >= 2);
  // One waypoint a metre along the ~50 m UGV path, from its first to its last point.
  CHECK(uav.size() == Approx(50).margin(2));
  CHECK(uav.front().x() == Approx(ugv.front().x()).margin(1e-6));
  CHECK(uav.back().x() == Approx(ugv.back().x()).margin(1e-6));
  for (const Eigen::Vector3d& p : uav) {
    CHECK(p.y() == Approx(0.0).margin(0.1));
    CHECK(p.z() == Approx(-1.2 + 5.0).margin(0.1));
  }
}

TEST_CASE("--uav-params: a valid file applies, an unknown key is exit 4", "[plan]") {
  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "uav.pcd");
  const std::string params = dir() + "/uav.yaml";
  pcd_test::write_bytes(params, "reference:\n  desired_height_m: 4.0\n");
  const Result ok = run_plan({"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2()),
                              "--uav-params", params});
  REQUIRE(ok.status == 0);
  const std::vector<Eigen::Vector3d> uav = path_points(ok.out, "uav_path");
  REQUIRE(!uav.empty());
  CHECK(uav.front().z() == Approx(-1.2 + 4.0).margin(0.1));
  CHECK_THAT(ok.out, Contains("\"uav_params\": \"" + params + "\""));
  pcd_test::write_bytes(params, "safety:\n  r_save_m: 1.0\n");
  const Result bad = run_plan({"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2()),
                               "--uav-params", params});
  CHECK(bad.status == 4);
  CHECK_THAT(bad.err, Contains("r_save_m"));
}

TEST_CASE("no UGV path (invalid_input): uav_path is empty, the UAV holds", "[plan]") {
  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "uav.pcd");
  const Result r = run_plan({"--cloud", cloud, "--imu", "0,0,0"});
  CHECK(r.status == 6);
  CHECK_THAT(r.out, Contains("\"uav_path\": []"));
  CHECK_THAT(r.out, Contains("\"reason\": \"UAV holds: the UGV path has 0 points"));
}

TEST_CASE("--params: a file that fixes the diameter, a missing one, an unknown key", "[plan]") {
  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "scan.pcd");
  const std::string imu = imu_text(scan().specific_force_mps2());
  const std::string good = dir() + "/good.yaml";
  flisp::test::write_file(good, "attitude:\n  tunnel_diameter_m: 13.0\n");
  const Result fixed = run_plan({"--cloud", cloud, "--imu", imu, "--params", good});
  CHECK(fixed.status == 0);
  CHECK_THAT(fixed.out, Contains("\"tunnel_diameter_estimated\": false"));
  CHECK_THAT(fixed.out, Contains("\"params\": \"" + good + "\""));

  const Result missing = run_plan({"--cloud", cloud, "--imu", imu, "--params", dir() + "/no.yaml"});
  CHECK(missing.status == 4);
  CHECK_THAT(missing.err, Contains("no.yaml") && Contains("cannot read the parameter file"));

  const std::string bad = dir() + "/bad.yaml";
  flisp::test::write_file(bad, "attitude:\n  tunnel_diameter: 13.0\n");
  const Result unknown = run_plan({"--cloud", cloud, "--imu", imu, "--params", bad});
  CHECK(unknown.status == 4);
  CHECK_THAT(unknown.err, Contains("bad.yaml:2") && Contains("tunnel_diameter"));
  CHECK(unknown.out.empty());
}

TEST_CASE("bad PCD files: exit 3 and a message naming the file and the problem", "[plan]") {
  const std::string binary = pcd_test::read_bytes(write_scan(scan(), PcdEncoding::binary, "b.pcd"));
  const std::string compressed =
      pcd_test::read_bytes(write_scan(scan(), PcdEncoding::binary_compressed, "c.pcd"));
  struct Case {
    const char* name;
    std::string bytes;
    const char* message;
  };
  std::string no_x = pcd_test::replace_header_line(binary, "FIELDS", "FIELDS a y z intensity");
  const std::vector<Case> cases = {
      {"truncated binary", binary.substr(0, binary.size() / 2), "binary data is truncated"},
      {"truncated binary_compressed",
       compressed.substr(0, pcd_test::compressed_block_end(compressed) - 100),
       "binary_compressed data is truncated"},
      {"POINTS too large", pcd_test::replace_header_line(binary, "POINTS", "POINTS 70000"),
       ":10: POINTS 70000 differs from WIDTH 1024 x HEIGHT 64 = 65536"},
      {"SIZE mismatch", pcd_test::replace_header_line(binary, "SIZE", "SIZE 4 4 4"),
       ":4: SIZE has 3 values, but FIELDS (line 3) names 4 fields"},
      {"TYPE mismatch", pcd_test::replace_header_line(binary, "TYPE", "TYPE F F F U U"),
       ":5: TYPE has 5 values"},
      {"COUNT mismatch", pcd_test::replace_header_line(binary, "COUNT", "COUNT 1 1 1"),
       ":6: COUNT has 3 values"},
      {"no x field", no_x, ":3: no 'x' field (fields: a y z intensity)"},
      {"garbage", "\x7f" "ELF\x02\x01\x01 not a point cloud at all", "not a PCD file"},
      {"empty file", "", "the file is empty (0 bytes)"},
  };
  const std::string imu = "0,0,9.81";
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir() + "/bad.pcd";
    pcd_test::write_bytes(path, c.bytes);
    const Result r = run_plan({"--cloud", path, "--imu", imu});
    CHECK(r.status == 3);
    CHECK_THAT(r.err, Contains("flisp plan: " + path) && Contains(c.message));
    CHECK(r.out.empty());
  }
  const Result directory = run_plan({"--cloud", dir(), "--imu", imu});
  CHECK(directory.status == 3);
  CHECK_THAT(directory.err, Contains("is a directory, not a PCD file"));
  const Result missing = run_plan({"--cloud", dir() + "/missing.pcd", "--imu", imu});
  CHECK(missing.status == 3);
  CHECK_THAT(missing.err, Contains("missing.pcd: cannot read the PCD file (No such file"));
}

TEST_CASE("a file of 0 points and a zero IMU vector are invalid_input: exit 6", "[plan]") {
  const std::string empty = dir() + "/empty.pcd";
  pcd_test::write_bytes(empty, "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                               "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n");
  const Result r = run_plan({"--cloud", empty, "--imu", "0,0,9.81"});
  CHECK(r.status == 6);
  CHECK_THAT(r.out, Contains("\"status\": \"invalid_input\"") &&
                        Contains("the cloud is empty") &&
                        Contains("\"ugv_path\": []"));
  CHECK_THAT(r.err, Contains("flisp plan: invalid_input: ") && Contains("the cloud is empty"));

  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "scan.pcd");
  const Result zero = run_plan({"--cloud", cloud, "--imu", "0,0,0"});
  CHECK(zero.status == 6);
  CHECK_THAT(zero.out, Contains("\"status\": \"invalid_input\""));
}

TEST_CASE("command-line errors: exit 2 and what is wrong", "[plan]") {
  const std::string cloud = dir() + "/any.pcd";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const std::vector<Case> cases = {
      {{"--cloud", cloud, "--imu", "9.81"}, "--imu '9.81' must be three numbers AX,AY,AZ"},
      {{"--cloud", cloud, "--imu", "0,0"}, "must be three numbers"},
      {{"--cloud", cloud, "--imu", "0,0,9.81,1"}, "must be three numbers"},
      {{"--cloud", cloud, "--imu", "0,g,9.81"}, "AY 'g' is not a number"},
      {{"--cloud", cloud, "--imu", "0,0,"}, "AZ '' is not a number"},
      {{"--cloud", cloud, "--imu", "nan,0,9.81"}, "AX 'nan' is not finite"},
      {{"--cloud", cloud, "--imu", "0,0,1e999"}, "AZ '1e999' is not finite"},
      {{"--cloud", cloud}, "--imu AX,AY,AZ is required"},
      {{"--imu", "0,0,9.81"}, "--cloud FRAME.pcd is required"},
      {{"--cloud", cloud, "--imu", "0,0,9.81", "--cloud", cloud}, "--cloud given twice"},
      {{"--cloud", cloud, "--imu", "0,0,9.81", "--frobnicate"}, "unknown argument '--frobnicate'"},
      {{"--cloud", cloud, "--imu"}, "--imu needs a value"},
      {{"--cloud", cloud, "--imu", "0,0,9.81", "--uav-params", "a", "--uav-params", "b"},
       "--uav-params given twice"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    const Result r = run_plan(c.args);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains(c.message) && Contains("flisp plan --help"));
  }
  const Result help = run_plan({"--help"});
  CHECK(help.status == 0);
  for (const char* topic : {"binary_compressed", "x forward, y left, z up", "ugv_path",
                            "uav_path", "--uav-params", "timing_ms", "exit status:",
                            "invalid_input"}) {
    CHECK_THAT(help.out, Contains(topic));
  }
  CHECK(run_plan({}).status == 2);
}

TEST_CASE("a --json file that cannot be written: exit 1", "[plan]") {
  const std::string cloud = write_scan(scan(), PcdEncoding::binary, "scan.pcd");
  const Result r = run_plan({"--cloud", cloud, "--imu", imu_text(scan().specific_force_mps2()),
                             "--json", dir() + "/no/such/dir/plan.json"});
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Contains("cannot write") && Contains("plan.json"));
}

}  // namespace

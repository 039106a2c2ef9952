// `flisp bench compare --quick` into a temporary folder: it completes, writes
// report.md, report.json and the plots, and the JSON holds all nine Table I
// scenarios and the tunnel, each with the three planners' figures.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/json_reader.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::JsonNode;

std::string read_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

bool is_png(const std::string& path) {
  const std::string bytes = read_file(path);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// Every planner of `planners` planned `frames` frames, each counted in one
// status, and took a positive time.
void check_planners(const JsonNode& planners, double frames) {
  for (const char* key : {"flisp", "astar", "rrt_star"}) {
    INFO("planner " << key);
    const JsonNode& p = planners.at(key);
    CHECK(p.at("frames").number == frames);
    double counted = 0.0;
    for (const auto& [status, n] : p.at("statuses").members) counted += n.number;
    CHECK(counted == frames);
    CHECK(p.at("time_ms.median").number > 0.0);
    CHECK(p.at("time_ms.max").number >= p.at("time_ms.median").number);
  }
}

}  // namespace

TEST_CASE("flisp bench compare --quick writes the report, its JSON and the plots", "[bench]") {
  const std::string dir = flisp::test::make_temp_dir("compare_smoke") + "/out";
  // World files through $FLISP_SOURCE_DIR, which ctest sets and the child inherits.
  flisp::test::ChildProcess child({flisp::test::flisp_program(), "bench", "compare", "--quick", "--out", dir});
  const int status = child.wait_exit(std::chrono::minutes(4));
  INFO(child.output());
  REQUIRE(status == 0);
  CHECK(child.output().find("bench compare: complete, 9 scenarios, 3 planners") != std::string::npos);
  CHECK(read_file(dir + "/report.md").find("## Table III") != std::string::npos);
  CHECK(is_png(dir + "/runtime_distributions.png"));
  CHECK(is_png(dir + "/runtime_tunnel.png"));
  for (int n = 1; n <= 9; ++n) {
    CHECK(is_png(dir + "/paths_s" + std::to_string(n) + ".png"));
    CHECK(is_png(dir + "/runtime_s" + std::to_string(n) + ".png"));
  }

  const JsonNode doc = flisp::core::parse_json(read_file(dir + "/report.json"));
  CHECK(doc.at("complete").boolean);
  CHECK(doc.at("quick").boolean);
  REQUIRE(doc.at("planners").elements.size() == 3);
  const std::vector<JsonNode>& scenarios = doc.at("table1.scenarios").elements;
  REQUIRE(scenarios.size() == 9);
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    INFO("scenario " << i + 1);
    CHECK(scenarios[i].at("number").number == static_cast<double>(i + 1));
    CHECK(scenarios[i].at("frames").number == 3.0);
    check_planners(scenarios[i].at("planners"), 3.0);
    CHECK(scenarios[i].at("paper.ugv_ms").number > 0.0);
    CHECK(scenarios[i].at("uav.time_ms.count").number == 3.0);
  }
  const double tunnel_frames = doc.at("table3.frames").number;
  CHECK(tunnel_frames >= 5.0);  // 3 to 150 m every 25 m
  check_planners(doc.at("table3.planners"), tunnel_frames);
  CHECK(doc.at("table3.speedup_vs_astar").number > 0.0);
  CHECK(doc.at("goals").elements.size() == 8);
}

TEST_CASE("flisp bench compare refuses a bad option with a message naming it", "[bench]") {
  flisp::test::ChildProcess child({flisp::test::flisp_program(), "bench", "compare", "--trials", "0"});
  CHECK(child.wait_exit(std::chrono::seconds(30)) == 2);
  CHECK(child.output().find("--trials '0' must be an integer 1..100000") != std::string::npos);
}

// Bad deployments are refused before anything starts, with a message naming
// the file, the line, the key or component, the bad value and what is allowed.
// DDS domain 161.
#include <catch2/catch.hpp>

#include "tests/support/child_process.h"

using flisp::test::ChildProcess;
using namespace std::chrono_literals;

namespace {
struct Result {
  int status;
  std::string output;
};

Result flisp_on(const std::string& yaml, const std::vector<std::string>& command) {
  const std::string dir = flisp::test::make_temp_dir("flisp-config");
  const std::string file = dir + "/bad.yaml";
  flisp::test::write_file(file, yaml);
  std::vector<std::string> argv{flisp::test::flisp_program()};
  for (const auto& arg : command) argv.push_back(arg == "FILE" ? file : arg);
  ChildProcess child(argv);
  const int status = child.wait_exit(30s);
  return {status, child.output()};
}

const char* kHeader = R"(name: bad
domain_id: 161
transport: {interfaces: [127.0.0.1]}
processes:
  - name: only
    components:
)";
}  // namespace

TEST_CASE("a parameter out of range names the field, the value, the range and the line") {
  const std::string yaml = std::string(kHeader) +
                           "      - {name: lidar, type: demo/synthetic_cloud_source, params: {rate_hz: -3}}\n";
  for (const auto& command : {std::vector<std::string>{"check", "FILE"},
                              std::vector<std::string>{"run", "FILE", "--process", "only"}}) {
    const Result result = flisp_on(yaml, command);
    CHECK(result.status == 1);
    CHECK_THAT(result.output, Catch::Contains("bad.yaml:7:"));
    CHECK_THAT(result.output, Catch::Contains("rate_hz"));
    CHECK_THAT(result.output, Catch::Contains("-3"));
    CHECK_THAT(result.output, Catch::Contains("[0.1, 100]"));
  }
}

TEST_CASE("an unknown component type lists the registered ones") {
  const Result result = flisp_on(std::string(kHeader) + "      - {name: x, type: demo/no_such}\n",
                                 {"check", "FILE"});
  CHECK(result.status == 1);
  CHECK_THAT(result.output, Catch::Contains("demo/no_such"));
  CHECK_THAT(result.output, Catch::Contains("demo/synthetic_cloud_source"));
}

TEST_CASE("an unknown key in the deployment is refused with its location") {
  const Result result = flisp_on(std::string(kHeader) +
                                     "      - {name: m, type: demo/cloud_monitor, parmas: {}}\n",
                                 {"run", "FILE", "--process", "only"});
  CHECK(result.status == 1);
  CHECK_THAT(result.output, Catch::Contains("bad.yaml:7:"));
  CHECK_THAT(result.output, Catch::Contains("parmas"));
}

TEST_CASE("an input nobody publishes is reported by check, naming the topic") {
  const Result result = flisp_on(std::string(kHeader) +
                                     "      - {name: m, type: demo/cloud_monitor, remap: {cloud: nowhere}}\n",
                                 {"check", "FILE"});
  CHECK(result.status == 1);
  CHECK_THAT(result.output, Catch::Contains("nowhere"));
}

TEST_CASE("a broken YAML file and a missing file are errors, not crashes") {
  const Result broken = flisp_on("name: [unclosed\n", {"check", "FILE"});
  CHECK(broken.status == 1);
  CHECK_THAT(broken.output, Catch::Contains("bad.yaml:"));
  ChildProcess missing({flisp::test::flisp_program(), "check", "/nonexistent/deployment.yaml"});
  CHECK(missing.wait_exit(30s) == 1);
  CHECK_THAT(missing.output(), Catch::Contains("/nonexistent/deployment.yaml"));
}

TEST_CASE("an unknown process name lists the deployment's processes") {
  const Result result = flisp_on(std::string(kHeader) + "      - {name: m, type: demo/cloud_monitor}\n",
                                 {"run", "FILE", "--process", "ghost"});
  CHECK(result.status == 1);
  CHECK_THAT(result.output, Catch::Contains("ghost"));
  CHECK_THAT(result.output, Catch::Contains("only"));
}

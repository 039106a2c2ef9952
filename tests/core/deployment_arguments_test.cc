// Deployment arguments: declared with defaults, substituted as ${name},
// overridden from the command line (--name value, --name=value, --choice).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/deployment.h"
#include "core/errors.h"

namespace {

using flisp::core::ConfigError;
using flisp::core::Deployment;
using flisp::core::parse_deployment;

const std::string kMission = R"(name: mission
domain_id: 3
arguments:
  world: {default: config/worlds/straight.yaml, help: world file}
  rate: {default: "10"}
  pace: {default: fast, choices: {fast: 0, realtime: 1}, help: clock pace}
processes:
  - name: main
    components:
      - name: source
        type: test/anything
        params: {world: "${world}", rate_hz: "${rate}", factor: "${pace}", label: "at-${rate}-hz"}
)";

std::string param(const Deployment& d, const std::string& key) {
  return *d.processes.at(0).components.at(0).parameters.scalar(key);
}

std::string error_of(const std::string& text, const std::vector<std::string>& options) {
  try {
    parse_deployment(text, "mission.yaml", options);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("arguments: defaults are substituted, and the values kept", "[deployment]") {
  const Deployment d = parse_deployment(kMission, "mission.yaml");
  CHECK(param(d, "world") == "config/worlds/straight.yaml");
  CHECK(param(d, "rate_hz") == "10");
  CHECK(param(d, "factor") == "0");
  CHECK(param(d, "label") == "at-10-hz");
  REQUIRE(d.arguments.size() == 3);
  CHECK(d.arguments[2].name == "pace");
  CHECK(d.arguments[2].value == "fast");
}

TEST_CASE("arguments: the command line overrides them in every spelling", "[deployment]") {
  const Deployment d = parse_deployment(
      kMission, "mission.yaml", {"--world", "/data/w.yaml", "--rate=20", "--realtime"});
  CHECK(param(d, "world") == "/data/w.yaml");
  CHECK(param(d, "rate_hz") == "20");
  CHECK(param(d, "factor") == "1");
  CHECK(param(parse_deployment(kMission, "m.yaml", {"--pace", "realtime"}), "factor") == "1");
}

TEST_CASE("arguments: mistakes are named", "[deployment]") {
  CHECK_THAT(error_of(kMission, {"--wrld", "x"}),
             Catch::Contains("unknown option --wrld; this deployment takes --world, --rate, --pace, "
                             "--fast, --realtime"));
  CHECK_THAT(error_of(kMission, {"--world"}), Catch::Contains("option --world needs a value (world file)"));
  CHECK_THAT(error_of(kMission, {"--pace", "slow"}),
             Catch::Contains("'slow' is not a choice of argument 'pace' (choices: fast, realtime)"));
  CHECK_THAT(error_of(kMission, {"--world", "a b"}),
             Catch::Contains("argument 'world' = 'a b': may contain only letters, digits"));
  CHECK_THAT(error_of(kMission, {"stray"}), Catch::Contains("unexpected argument 'stray'"));
  std::string undeclared = kMission;
  undeclared.replace(undeclared.find("${rate}"), 7, "${speed}");
  CHECK_THAT(error_of(undeclared, {}),
             Catch::Contains("mission.yaml:12:47: ${speed} names no argument"));
  std::string no_default = kMission;
  no_default.replace(no_default.find("{default: \"10\"}"), 15, "{help: x}");
  CHECK_THAT(error_of(no_default, {}), Catch::Contains("arguments.rate: needs a default"));
  CHECK_THAT(error_of("name: x\ndomain_id: 1\nprocesses: [{name: p, components: [{name: c, type: t, "
                      "params: {a: \"${a}\"}}]}]\n",
                      {}),
             Catch::Contains("${a} names no argument; this deployment declares no arguments"));
}

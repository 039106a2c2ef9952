// The mission ships twice: config/missions/tunnel.yaml (one process) and
// tunnel_processes.yaml (the same components over four processes). They must
// stay the same mission: the same arguments, and every component with the same
// type, parameters and remaps; only the clock's lockstep_processes differ.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "core/deployment.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::ComponentSpec;
using flisp::core::Deployment;

std::map<std::string, const ComponentSpec*> components_of(const Deployment& deployment) {
  std::map<std::string, const ComponentSpec*> components;
  for (const auto& process : deployment.processes) {
    for (const auto& component : process.components) components[component.name] = &component;
  }
  return components;
}

std::string parameters_text(const ComponentSpec& component) {
  YAML::Node node = YAML::Clone(component.parameters.node());
  if (node.IsMap()) node.remove("lockstep_processes");
  return YAML::Dump(node);
}

}  // namespace

TEST_CASE("the one-process and the multi-process mission run the same components alike") {
  const Deployment one =
      flisp::core::load_deployment(flisp::test::source_path("config/missions/tunnel.yaml"));
  const Deployment many = flisp::core::load_deployment(
      flisp::test::source_path("config/missions/tunnel_processes.yaml"));
  REQUIRE(one.processes.size() == 1);
  CHECK(many.processes.size() == 4);

  REQUIRE(one.arguments.size() == many.arguments.size());
  for (std::size_t i = 0; i < one.arguments.size(); ++i) {
    INFO("argument " << one.arguments[i].name);
    CHECK(one.arguments[i].name == many.arguments[i].name);
    if (one.arguments[i].name != "domain") {
      CHECK(one.arguments[i].default_value == many.arguments[i].default_value);
    }
  }
  CHECK(one.clock.mode == many.clock.mode);

  const auto mine = components_of(one);
  const auto theirs = components_of(many);
  CHECK(mine.size() == theirs.size());
  for (const auto& [name, component] : mine) {
    INFO("component " << name);
    const auto found = theirs.find(name);
    REQUIRE(found != theirs.end());
    CHECK(component->type == found->second->type);
    CHECK(component->remap == found->second->remap);
    CHECK(parameters_text(*component) == parameters_text(*found->second));
  }
  // Every process of the spread mission takes part in the lock-step barrier.
  const auto clock = theirs.at("clock");
  const auto listed = clock->parameters.scalar_list("lockstep_processes");
  REQUIRE(listed.has_value());
  CHECK(listed->size() == many.processes.size());
  // The monitor's process ends the launch when the mission is over.
  bool monitor_ends = false;
  for (const auto& process : many.processes) {
    for (const auto& component : process.components) {
      if (component.type == "mission/monitor") monitor_ends = process.ends_launch;
    }
  }
  CHECK(monitor_ends);
}

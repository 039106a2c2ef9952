// flisp component list | describe TYPE: the component types built into flisp,
// and for one type its ports, timers and parameters with defaults.
#include <algorithm>
#include <iomanip>
#include <iostream>

#include "apps/flisp/commands.h"
#include "core/component_registry.h"
#include "core/recording_context.h"

namespace flisp::apps {

namespace {
int list_types() {
  for (const core::ComponentTypeEntry* entry : core::ComponentRegistry::all()) {
    std::cout << std::left << std::setw(36) << entry->type_name << entry->description << "\n";
  }
  return kExitOk;
}

int describe_type(const std::string& type_name) {
  const core::ComponentTypeEntry* entry = core::ComponentRegistry::find(type_name);
  if (entry == nullptr) {
    std::cerr << "flisp component: unknown type '" << type_name
              << "'; 'flisp component list' shows the registered types\n";
    return kExitFailure;
  }
  // Construct with default parameters to learn the declarations.
  core::ComponentSpec spec;
  spec.name = "describe";
  spec.type = type_name;
  core::RecordingContext context(spec, core::ClockMode::kReal);
  std::cout << type_name << ": " << entry->description << "\n";
  try {
    entry->factory(context);
  } catch (const std::exception& error) {
    // E.g. a required file parameter: the declarations made so far still show.
    std::cout << "(with default parameters it does not load, so its ports are not known: "
              << error.what() << ")\n";
  }
  // Columns as wide as the longest entry (at least the historic 22 / 10 / 20),
  // so that a long name never runs into its type.
  std::size_t name_width = 22;
  std::size_t type_width = 10;
  for (const core::ParameterDescription& p : context.parameters_described()) {
    name_width = std::max(name_width, p.name.size() + 2);
    type_width = std::max(type_width, p.type.size() + 1);
  }
  std::size_t port_width = 20;
  for (const core::DeclaredPort& port : context.ports()) {
    port_width = std::max(port_width, port.port.size() + 2);
  }
  for (const core::DeclaredTimer& timer : context.timers()) {
    port_width = std::max(port_width, timer.name.size() + 2);
  }
  const auto width = [](std::size_t w) { return std::setw(static_cast<int>(w)); };
  if (!context.parameters_described().empty()) std::cout << "\nparameters:\n";
  for (const core::ParameterDescription& p : context.parameters_described()) {
    std::cout << "  " << std::left << width(name_width) << p.name << width(type_width) << p.type
              << " default " << (p.default_value.empty() ? "''" : p.default_value)
              << (p.constraint.empty() ? "" : ", " + p.constraint) << "\n      " << p.description
              << "\n";
  }
  std::cout << "\nports:\n";
  for (const core::DeclaredPort& port : context.ports()) {
    std::cout << "  " << (port.is_input ? "input  " : "output ") << std::left << width(port_width)
              << port.port << port.type->idl_name << "  (" << core::to_string(port.qos) << ")\n";
  }
  if (!context.timers().empty()) std::cout << "\ntimers:\n";
  for (const core::DeclaredTimer& timer : context.timers()) {
    std::cout << "  " << std::left << width(port_width) << timer.name << timer.period_s << " s\n";
  }
  return kExitOk;
}
}  // namespace

int component_command(const Args& args) {
  if (args.size() == 1 && args[0] == "list") return list_types();
  if (args.size() == 2 && args[0] == "describe") return describe_type(args[1]);
  std::cout << "usage: flisp component list\n       flisp component describe TYPE\n";
  return args.empty() || args[0] == "--help" ? kExitOk : kExitUsage;
}

}  // namespace flisp::apps

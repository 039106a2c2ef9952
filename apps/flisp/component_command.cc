// flisp component list | describe TYPE: the component types built into flisp,
// and for one type its ports, timers and parameters with defaults.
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
  if (!context.parameters_described().empty()) std::cout << "\nparameters:\n";
  for (const core::ParameterDescription& p : context.parameters_described()) {
    std::cout << "  " << std::left << std::setw(22) << p.name << std::setw(10) << p.type
              << " default " << (p.default_value.empty() ? "''" : p.default_value)
              << (p.constraint.empty() ? "" : ", " + p.constraint) << "\n      " << p.description
              << "\n";
  }
  std::cout << "\nports:\n";
  for (const core::DeclaredPort& port : context.ports()) {
    std::cout << "  " << (port.is_input ? "input  " : "output ") << std::left << std::setw(20)
              << port.port << port.type->idl_name << "  (" << core::to_string(port.qos) << ")\n";
  }
  if (!context.timers().empty()) std::cout << "\ntimers:\n";
  for (const core::DeclaredTimer& timer : context.timers()) {
    std::cout << "  " << std::left << std::setw(20) << timer.name << timer.period_s << " s\n";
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

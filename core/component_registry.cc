#include "core/component_registry.h"

#include <cstdlib>
#include <iostream>
#include <map>
#include <utility>

namespace flisp::core {

namespace {
// Built on first use, so registrations from static initialisers of any
// translation unit find it constructed.
std::map<std::string, ComponentTypeEntry>& entries() {
  static std::map<std::string, ComponentTypeEntry> registry;
  return registry;
}
}  // namespace

bool ComponentRegistry::add(const std::string& type_name, const std::string& description,
                            ComponentFactory factory) {
  const bool inserted =
      entries()
          .emplace(type_name, ComponentTypeEntry{type_name, description, std::move(factory)})
          .second;
  if (!inserted) {
    std::cerr << "flisp: component type '" << type_name
              << "' is registered twice (two FLISP_REGISTER_COMPONENT with one name)\n";
    std::abort();
  }
  return true;
}

const ComponentTypeEntry* ComponentRegistry::find(const std::string& type_name) {
  const auto it = entries().find(type_name);
  return it == entries().end() ? nullptr : &it->second;
}

std::vector<const ComponentTypeEntry*> ComponentRegistry::all() {
  std::vector<const ComponentTypeEntry*> result;
  for (const auto& [name, entry] : entries()) result.push_back(&entry);
  return result;
}

}  // namespace flisp::core

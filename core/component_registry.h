// Components register by type name; a process creates the ones its config lists.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/component.h"

namespace flisp::core {

using ComponentFactory = std::function<std::unique_ptr<Component>(ComponentContext&)>;

struct ComponentTypeEntry {
  std::string type_name;
  std::string description;
  ComponentFactory factory;
};

class ComponentRegistry {
 public:
  /// Registers a type; aborts on a duplicate name (a build defect, not user input).
  static bool add(const std::string& type_name, const std::string& description,
                  ComponentFactory factory);
  /// The entry, or null when no such type is registered.
  static const ComponentTypeEntry* find(const std::string& type_name);
  /// All registered types, sorted by name.
  static std::vector<const ComponentTypeEntry*> all();
};

}  // namespace flisp::core

#define FLISP_CONCAT_INNER(a, b) a##b
#define FLISP_CONCAT(a, b) FLISP_CONCAT_INNER(a, b)

/// Registers `Class` (constructible from ComponentContext&) as `type_name`.
#define FLISP_REGISTER_COMPONENT(type_name, Class, description)                         \
  namespace {                                                                           \
  const bool FLISP_CONCAT(flisp_registered_, __LINE__) = ::flisp::core::ComponentRegistry::add( \
      type_name, description, [](::flisp::core::ComponentContext& context) {            \
        return std::unique_ptr<::flisp::core::Component>(new Class(context));           \
      });                                                                               \
  }

#include "core/type_info.h"

#include "core/introspection/idl_parser.h"
#include "core/type_info_impl.h"

#include <stdexcept>

namespace flisp::core {

namespace {
std::string known_type_names() {
  std::string names;
  for (const TypeInfo& info : registered_types()) {
    names += (names.empty() ? "" : ", ") + info.idl_name;
  }
  return names;
}
}  // namespace

const TypeInfo& type_info_by_name(const std::string& name) {
  const std::string idl_name = split_dds_type_name(name).idl_name;
  for (const TypeInfo& info : registered_types()) {
    if (info.idl_name == idl_name) return info;
  }
  throw std::invalid_argument("unknown message type '" + name + "'; known types: " +
                              known_type_names());
}

const TypeInfo& type_info_by_cpp_type(std::type_index type) {
  for (const TypeInfo& info : registered_types()) {
    if (info.cpp_type == type) return info;
  }
  throw std::invalid_argument(std::string("C++ type ") + type.name() +
                              " is not a message type generated from idl/; known types: " +
                              known_type_names());
}

bool idl_struct_is_bounded(const char* idl_text, const std::string& idl_name) {
  const introspection::TypeTable types = introspection::parse_idl(idl_text, idl_name);
  return introspection::is_bounded(types.get_struct(idl_name));
}

DdsTypeName split_dds_type_name(const std::string& dds_type_name) {
  const auto pos = dds_type_name.rfind('#');
  if (pos == std::string::npos) return {dds_type_name, ""};
  return {dds_type_name.substr(0, pos), dds_type_name.substr(pos + 1)};
}

}  // namespace flisp::core

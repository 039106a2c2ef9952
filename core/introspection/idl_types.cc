#include "core/introspection/idl_types.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace flisp::introspection {

const char* primitive_name(Primitive primitive) {
  switch (primitive) {
    case Primitive::kBool: return "boolean";
    case Primitive::kChar: return "char";
    case Primitive::kWchar: return "wchar";
    case Primitive::kOctet: return "octet";
    case Primitive::kInt8: return "int8";
    case Primitive::kUint8: return "uint8";
    case Primitive::kInt16: return "int16";
    case Primitive::kUint16: return "uint16";
    case Primitive::kInt32: return "int32";
    case Primitive::kUint32: return "uint32";
    case Primitive::kInt64: return "int64";
    case Primitive::kUint64: return "uint64";
    case Primitive::kFloat32: return "float";
    case Primitive::kFloat64: return "double";
  }
  return "?";
}

std::size_t primitive_size(Primitive primitive) {
  switch (primitive) {
    case Primitive::kBool:
    case Primitive::kChar:
    case Primitive::kOctet:
    case Primitive::kInt8:
    case Primitive::kUint8: return 1;
    case Primitive::kInt16:
    case Primitive::kUint16: return 2;
    case Primitive::kWchar:
    case Primitive::kInt32:
    case Primitive::kUint32:
    case Primitive::kFloat32: return 4;
    case Primitive::kInt64:
    case Primitive::kUint64:
    case Primitive::kFloat64: return 8;
  }
  return 1;
}

std::string describe(const TypeSpec& type) {
  const auto bounded = [&](const std::string& base) {
    return type.bound == 0 ? base : base + "<" + std::to_string(type.bound) + ">";
  };
  switch (type.kind) {
    case TypeSpec::Kind::kPrimitive: return primitive_name(type.primitive);
    case TypeSpec::Kind::kString: return bounded("string");
    case TypeSpec::Kind::kWstring: return bounded("wstring");
    case TypeSpec::Kind::kSequence: {
      std::string text = "sequence<" + describe(*type.element);
      if (type.bound != 0) text += ", " + std::to_string(type.bound);
      return text + ">";
    }
    case TypeSpec::Kind::kArray: {
      // T[2][3] is an array of 2 arrays of 3: the outer length comes first.
      std::string dims;
      const TypeSpec* element = &type;
      while (element->kind == TypeSpec::Kind::kArray) {
        dims += "[" + std::to_string(element->length) + "]";
        element = element->element.get();
      }
      return describe(*element) + dims;
    }
    case TypeSpec::Kind::kEnum: return type.enum_def->name;
    case TypeSpec::Kind::kStruct: return type.struct_def->name;
  }
  return "?";
}

std::uint64_t min_wire_size(const TypeSpec& type) {
  switch (type.kind) {
    case TypeSpec::Kind::kPrimitive: return primitive_size(type.primitive);
    case TypeSpec::Kind::kString:
    case TypeSpec::Kind::kWstring:
    case TypeSpec::Kind::kSequence:
    case TypeSpec::Kind::kEnum: return 4;
    case TypeSpec::Kind::kArray: {
      const std::uint64_t element = min_wire_size(*type.element);
      if (element > std::numeric_limits<std::uint64_t>::max() / type.length) {
        return std::numeric_limits<std::uint64_t>::max();
      }
      return element * type.length;
    }
    case TypeSpec::Kind::kStruct: return type.struct_def->min_wire_size;
  }
  return 1;
}

namespace {
bool is_bounded(const TypeSpec& type, std::vector<const StructDef*>& open_structs);

bool is_bounded(const StructDef& type, std::vector<const StructDef*>& open_structs) {
  if (std::find(open_structs.begin(), open_structs.end(), &type) != open_structs.end()) {
    return false;  // recursive: no bound on the depth
  }
  open_structs.push_back(&type);
  bool bounded = type.base == nullptr || is_bounded(*type.base, open_structs);
  for (const Member& member : type.members) {
    bounded = bounded && is_bounded(*member.type, open_structs);
  }
  open_structs.pop_back();
  return bounded;
}

bool is_bounded(const TypeSpec& type, std::vector<const StructDef*>& open_structs) {
  switch (type.kind) {
    case TypeSpec::Kind::kPrimitive:
    case TypeSpec::Kind::kEnum: return true;
    case TypeSpec::Kind::kString:
    case TypeSpec::Kind::kWstring: return type.bound > 0;
    case TypeSpec::Kind::kSequence: return type.bound > 0 && is_bounded(*type.element, open_structs);
    case TypeSpec::Kind::kArray: return is_bounded(*type.element, open_structs);
    case TypeSpec::Kind::kStruct: return is_bounded(*type.struct_def, open_structs);
  }
  return false;
}
}  // namespace

bool is_bounded(const TypeSpec& type) {
  std::vector<const StructDef*> open_structs;
  return is_bounded(type, open_structs);
}

bool is_bounded(const StructDef& type) {
  std::vector<const StructDef*> open_structs;
  return is_bounded(type, open_structs);
}

const Enumerator* EnumDef::find(std::uint32_t value) const {
  for (const Enumerator& enumerator : enumerators) {
    if (enumerator.value == value) return &enumerator;
  }
  return nullptr;
}

namespace {
std::string_view without_global_prefix(std::string_view name) {
  return name.substr(0, 2) == "::" ? name.substr(2) : name;
}
}  // namespace

const TypeTable::Entry* TypeTable::find_entry(std::string_view name, DeclKind kind) const {
  const auto it = index_.find(without_global_prefix(name));
  if (it == index_.end() || it->second.kind != kind) return nullptr;
  return &it->second;
}

const StructDef* TypeTable::find_struct(std::string_view name) const {
  const Entry* entry = find_entry(name, DeclKind::kStruct);
  return entry ? structs_[entry->index].get() : nullptr;
}

const EnumDef* TypeTable::find_enum(std::string_view name) const {
  const Entry* entry = find_entry(name, DeclKind::kEnum);
  return entry ? enums_[entry->index].get() : nullptr;
}

const TypedefDef* TypeTable::find_typedef(std::string_view name) const {
  const Entry* entry = find_entry(name, DeclKind::kTypedef);
  return entry ? typedefs_[entry->index].get() : nullptr;
}

const ConstDef* TypeTable::find_const(std::string_view name) const {
  const Entry* entry = find_entry(name, DeclKind::kConst);
  return entry ? consts_[entry->index].get() : nullptr;
}

const StructDef& TypeTable::get_struct(std::string_view name) const {
  if (const StructDef* found = find_struct(name)) return *found;
  std::string known;
  for (const auto& def : structs_) known += (known.empty() ? "" : ", ") + def->name;
  throw std::invalid_argument("no struct '" + std::string(name) +
                              "' in the IDL; its structs are: " + (known.empty() ? "(none)" : known));
}

std::vector<std::string> TypeTable::struct_names() const {
  std::vector<std::string> names;
  names.reserve(structs_.size());
  for (const auto& def : structs_) names.push_back(def->name);
  return names;
}

bool TypeTable::contains(std::string_view name) const {
  return index_.count(without_global_prefix(name)) != 0;
}

void TypeTable::add_entry(const std::string& name, DeclKind kind, std::size_t index) {
  if (!index_.emplace(name, Entry{kind, index}).second) {
    throw std::invalid_argument("'" + name + "' is already declared");
  }
}

StructDef& TypeTable::add_struct(const std::string& name) {
  add_entry(name, DeclKind::kStruct, structs_.size());
  structs_.push_back(std::make_unique<StructDef>());
  structs_.back()->name = name;
  return *structs_.back();
}

EnumDef& TypeTable::add_enum(const std::string& name) {
  add_entry(name, DeclKind::kEnum, enums_.size());
  enums_.push_back(std::make_unique<EnumDef>());
  enums_.back()->name = name;
  return *enums_.back();
}

TypedefDef& TypeTable::add_typedef(const std::string& name) {
  add_entry(name, DeclKind::kTypedef, typedefs_.size());
  typedefs_.push_back(std::make_unique<TypedefDef>());
  typedefs_.back()->name = name;
  return *typedefs_.back();
}

ConstDef& TypeTable::add_const(const std::string& name) {
  add_entry(name, DeclKind::kConst, consts_.size());
  consts_.push_back(std::make_unique<ConstDef>());
  consts_.back()->name = name;
  return *consts_.back();
}

}  // namespace flisp::introspection

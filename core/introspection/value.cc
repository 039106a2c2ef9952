#include "core/introspection/value.h"

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace flisp::introspection {

Value Value::from_bool(bool value) { return make<Kind::kBool>(value); }
Value Value::from_int(std::int64_t value) { return make<Kind::kInt>(value); }
Value Value::from_uint(std::uint64_t value) { return make<Kind::kUint>(value); }
Value Value::from_double(double value) { return make<Kind::kFloat>(Float{value, false}); }
Value Value::from_float(float value) { return make<Kind::kFloat>(Float{value, true}); }
Value Value::from_string(std::string value) { return make<Kind::kString>(std::move(value)); }
Value Value::from_enum(std::string enumerator, std::uint32_t number) {
  return make<Kind::kEnum>(Enum{std::move(enumerator), number});
}
Value Value::from_bytes(std::vector<std::uint8_t> bytes) { return make<Kind::kBytes>(std::move(bytes)); }
Value Value::from_array(std::vector<Value> elements) { return make<Kind::kArray>(std::move(elements)); }
Value Value::from_struct(std::vector<Field> fields) { return make<Kind::kStruct>(std::move(fields)); }

const char* kind_name(Value::Kind kind) {
  switch (kind) {
    case Value::Kind::kBool: return "bool";
    case Value::Kind::kInt: return "int";
    case Value::Kind::kUint: return "uint";
    case Value::Kind::kFloat: return "float";
    case Value::Kind::kString: return "string";
    case Value::Kind::kEnum: return "enum";
    case Value::Kind::kBytes: return "bytes";
    case Value::Kind::kArray: return "array";
    case Value::Kind::kStruct: return "struct";
  }
  return "?";
}

namespace {
std::string with_article(const std::string& noun) {
  return (noun.find_first_of("aeiou") == 0 ? "an " : "a ") + noun;
}
}  // namespace

void Value::wrong_kind(const char* wanted) const {
  throw std::invalid_argument("value is " + with_article(kind_name(kind())) + ", not " +
                              with_article(wanted));
}

bool Value::is_number() const {
  switch (kind()) {
    case Kind::kBool:
    case Kind::kInt:
    case Kind::kUint:
    case Kind::kFloat:
    case Kind::kEnum: return true;
    default: return false;
  }
}

bool Value::as_bool() const {
  if (const bool* value = std::get_if<bool>(&data_)) return *value;
  wrong_kind("bool");
}

std::int64_t Value::as_int() const {
  if (const auto* value = std::get_if<std::int64_t>(&data_)) return *value;
  if (const auto* value = std::get_if<std::uint64_t>(&data_)) {
    if (*value <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      return static_cast<std::int64_t>(*value);
    }
    throw std::invalid_argument("value " + std::to_string(*value) + " does not fit in an int64");
  }
  wrong_kind("int");
}

std::uint64_t Value::as_uint() const {
  if (const auto* value = std::get_if<std::uint64_t>(&data_)) return *value;
  if (const auto* value = std::get_if<std::int64_t>(&data_)) {
    if (*value >= 0) return static_cast<std::uint64_t>(*value);
    throw std::invalid_argument("value " + std::to_string(*value) + " is negative, not a uint");
  }
  wrong_kind("uint");
}

double Value::as_double() const {
  switch (kind()) {
    case Kind::kBool: return std::get<bool>(data_) ? 1.0 : 0.0;
    case Kind::kInt: return static_cast<double>(std::get<std::int64_t>(data_));
    case Kind::kUint: return static_cast<double>(std::get<std::uint64_t>(data_));
    case Kind::kFloat: return std::get<Float>(data_).value;
    case Kind::kEnum: return std::get<Enum>(data_).number;
    default: wrong_kind("number");
  }
}

bool Value::is_single_precision() const {
  if (const Float* value = std::get_if<Float>(&data_)) return value->single;
  wrong_kind("float");
}

const std::string& Value::as_string() const {
  if (const auto* value = std::get_if<std::string>(&data_)) return *value;
  wrong_kind("string");
}

const std::string& Value::enum_name() const {
  if (const Enum* value = std::get_if<Enum>(&data_)) return value->name;
  wrong_kind("enum");
}

std::uint32_t Value::enum_number() const {
  if (const Enum* value = std::get_if<Enum>(&data_)) return value->number;
  wrong_kind("enum");
}

const std::vector<std::uint8_t>& Value::as_bytes() const {
  if (const auto* value = std::get_if<std::vector<std::uint8_t>>(&data_)) return *value;
  wrong_kind("bytes");
}

const std::vector<Value>& Value::elements() const {
  if (const auto* value = std::get_if<std::vector<Value>>(&data_)) return *value;
  wrong_kind("array");
}

const std::vector<Field>& Value::fields() const {
  if (const auto* value = std::get_if<std::vector<Field>>(&data_)) return *value;
  wrong_kind("struct");
}

const Value* Value::field(std::string_view name) const {
  const auto* fields = std::get_if<std::vector<Field>>(&data_);
  if (fields == nullptr) return nullptr;
  for (const Field& f : *fields) {
    if (f.name == name) return &f.value;
  }
  return nullptr;
}

namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

[[noreturn]] void bad_path(std::string_view path, std::size_t pos, const char* expected) {
  throw std::invalid_argument("malformed field path '" + std::string(path) + "': expected " + expected +
                              " at character " + std::to_string(pos + 1));
}

}  // namespace

const Value* Value::find(std::string_view path) const {
  // The whole path is parsed even after a step finds nothing, so that a
  // malformed path always throws.
  const Value* current = this;
  std::size_t pos = 0;
  bool first = true;
  while (pos < path.size()) {
    if (path[pos] == '[') {
      std::size_t end = pos + 1;
      std::uint64_t index = 0;
      bool overflow = false;
      while (end < path.size() && path[end] >= '0' && path[end] <= '9') {
        overflow |= index > (std::numeric_limits<std::uint64_t>::max() - 9) / 10;
        index = index * 10 + static_cast<std::uint64_t>(path[end] - '0');
        ++end;
      }
      if (end == pos + 1) bad_path(path, end, "an index");
      if (end >= path.size() || path[end] != ']') bad_path(path, end, "']'");
      if (current != nullptr) {
        const auto* elements = std::get_if<std::vector<Value>>(&current->data_);
        current =
            elements != nullptr && !overflow && index < elements->size() ? &(*elements)[index] : nullptr;
      }
      pos = end + 1;
    } else {
      if (!first) {
        if (path[pos] != '.') bad_path(path, pos, "'.' or '['");
        ++pos;
      }
      std::size_t end = pos;
      while (end < path.size() && is_name_char(path[end])) ++end;
      if (end == pos) bad_path(path, pos, "a field name");
      if (current != nullptr) current = current->field(path.substr(pos, end - pos));
      pos = end;
    }
    first = false;
  }
  return current;
}

}  // namespace flisp::introspection

// A decoded message as a tree of plain values, for tools that handle any type:
// structs are fields by name in declaration order, arrays and sequences are
// element lists, scalars are int64/uint64/double/bool/string, enums are their
// enumerator name plus number, and octet/uint8 sequences and arrays are packed
// byte buffers (a 1 MB point cloud stays 1 MB).
//
// Example (the monitor pulling a number out of an arbitrary message):
//   const Value msg = decode_cdr(types, "flisp::msg::Path", data, size);
//   if (const Value* x = msg.find("poses[3].pose.position.x"); x && x->is_number()) {
//     plot(x->as_double());
//   }
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace flisp::introspection {

struct Field;

class Value {
 public:
  /// kArray holds both fixed arrays and sequences; kBytes holds arrays and
  /// sequences of octet or uint8.
  enum class Kind { kBool, kInt, kUint, kFloat, kString, kEnum, kBytes, kArray, kStruct };

  static Value from_bool(bool value);
  static Value from_int(std::int64_t value);
  static Value from_uint(std::uint64_t value);
  static Value from_double(double value);
  /// A float32 value; renders with float precision (0.1f as 0.1).
  static Value from_float(float value);
  /// Text as decoded: bytes, not checked to be UTF-8 (the renderers escape).
  static Value from_string(std::string value);
  static Value from_enum(std::string enumerator, std::uint32_t number);
  static Value from_bytes(std::vector<std::uint8_t> bytes);
  static Value from_array(std::vector<Value> elements);
  static Value from_struct(std::vector<Field> fields);

  Kind kind() const { return static_cast<Kind>(data_.index()); }

  /// True for kBool, kInt, kUint, kFloat and kEnum: what as_double() accepts.
  bool is_number() const;

  // Accessors throw std::invalid_argument naming the actual kind when called on
  // a value of another kind.

  bool as_bool() const;
  /// kInt, or kUint up to INT64_MAX.
  std::int64_t as_int() const;
  /// kUint, or kInt when not negative.
  std::uint64_t as_uint() const;
  /// Any number: bool as 0/1, an enum as its number. Integers above 2^53 round.
  double as_double() const;
  /// kFloat decoded from a float32.
  bool is_single_precision() const;
  const std::string& as_string() const;
  const std::string& enum_name() const;
  std::uint32_t enum_number() const;
  const std::vector<std::uint8_t>& as_bytes() const;
  const std::vector<Value>& elements() const;
  const std::vector<Field>& fields() const;

  /// The struct field `name`; nullptr when there is none or this is not a struct.
  const Value* field(std::string_view name) const;

  /// The value at a path of field names and indices, relative to this value:
  /// "header.stamp.sec", "poses[3].pose.position.x", "[2]" (on an array),
  /// "m[1][2]"; "" is this value. nullptr when a field does not exist, an index is out of range,
  /// or a step applies to the wrong kind (an index into a byte buffer included:
  /// read those with as_bytes()). Throws std::invalid_argument when the path is
  /// malformed ("a..b", "a[x]", "a[1").
  const Value* find(std::string_view path) const;

 private:
  struct Float {
    double value;
    bool single;
  };
  struct Enum {
    std::string name;
    std::uint32_t number;
  };
  // Alternatives in the order of Kind.
  using Data = std::variant<bool, std::int64_t, std::uint64_t, Float, std::string, Enum,
                            std::vector<std::uint8_t>, std::vector<Value>, std::vector<Field>>;

  /// Builds the alternative of `kind` in place.
  template <Kind kind, class T>
  static Value make(T&& value) {
    return Value(std::in_place_index<static_cast<std::size_t>(kind)>, std::forward<T>(value));
  }
  template <std::size_t index, class T>
  Value(std::in_place_index_t<index> tag, T&& value) : data_(tag, std::forward<T>(value)) {}
  [[noreturn]] void wrong_kind(const char* wanted) const;

  Data data_;
};

struct Field {
  std::string name;
  Value value;
};

/// "bool", "int", "uint", "float", "string", "enum", "bytes", "array", "struct".
const char* kind_name(Value::Kind kind);

}  // namespace flisp::introspection

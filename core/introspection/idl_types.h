// The type table an IDL text parses into: structs, enums, typedefs and
// constants, looked up by fully scoped name ("flisp::msg::PointCloud").
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flisp::introspection {

/// IDL primitive types. `short`, `long`, `long long` and their unsigned forms
/// map to kInt16..kUint64; `uint8` is a synonym of `octet` on the wire.
enum class Primitive {
  kBool,
  kChar,
  kWchar,
  kOctet,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
};

/// IDL spelling of a primitive: "boolean", "uint32", "double", ...
const char* primitive_name(Primitive primitive);

/// Size in bytes of a primitive in classic CDR as Fast CDR 1.x writes it, which
/// is also its alignment. wchar is 4 bytes there (XCDR2 would use 2).
std::size_t primitive_size(Primitive primitive);

struct EnumDef;
struct StructDef;

/// A type expression: the type of a member, typedef, constant or element.
/// Typedefs are resolved away: a member declared with a typedef'd type holds the
/// typedef's TypeSpec.
struct TypeSpec {
  enum class Kind { kPrimitive, kString, kWstring, kSequence, kArray, kEnum, kStruct };

  Kind kind = Kind::kPrimitive;
  Primitive primitive = Primitive::kBool;  ///< kPrimitive only
  std::uint32_t bound = 0;                 ///< kString, kWstring, kSequence: maximum length, 0 = unbounded
  std::uint32_t length = 0;  ///< kArray: element count, > 0 (T x[2][3] is an array of 2 arrays of 3)
  std::shared_ptr<const TypeSpec> element;  ///< kSequence, kArray: element type
  const EnumDef* enum_def = nullptr;        ///< kEnum: owned by the TypeTable
  const StructDef* struct_def = nullptr;    ///< kStruct: owned by the TypeTable
  int nesting = 0;  ///< sequences and arrays enclosing the innermost element type (0 if none)
};

/// IDL-like spelling of a type: "double[36]", "sequence<flisp::msg::PointField>", "string<8>".
std::string describe(const TypeSpec& type);

/// Fewest bytes one value of `type` takes in classic CDR, not counting alignment
/// padding; at least 1 for types from parse_idl. Saturates at UINT64_MAX for absurd fixed arrays. The
/// decoder uses it to reject sequence counts the remaining bytes cannot hold.
std::uint64_t min_wire_size(const TypeSpec& type);

/// True when every value of `type` has a bounded size: no unbounded string,
/// wstring or sequence anywhere inside, and no recursion (Fast DDS data sharing
/// needs bounded types).
bool is_bounded(const TypeSpec& type);

/// XCDR extensibility kind from @final, @appendable, @mutable or @extensibility(...).
enum class Extensibility { kFinal, kAppendable, kMutable };

struct Member {
  std::string name;
  std::shared_ptr<const TypeSpec> type;
  bool key = false;  ///< annotated @key
};

struct StructDef {
  std::string name;                 ///< fully scoped, e.g. "flisp::msg::Header"
  const StructDef* base = nullptr;  ///< `struct A : B`: B, whose members come first on the wire
  std::vector<Member> members;      ///< own members in declaration order (base's excluded)
  Extensibility extensibility = Extensibility::kFinal;
  /// As min_wire_size(), base included. parse_idl sets it (>= 1); a table built
  /// by hand must set it too (the decoder treats 0 as 1).
  std::uint64_t min_wire_size = 0;
};

/// As is_bounded(TypeSpec) for a struct, its base included.
bool is_bounded(const StructDef& type);

struct Enumerator {
  std::string name;     ///< unscoped, e.g. "PATH_VALID"
  std::uint32_t value;  ///< ordinal (0, 1, ... unless @value), sent as uint32
};

struct EnumDef {
  std::string name;  ///< fully scoped
  std::vector<Enumerator> enumerators;

  /// The enumerator with ordinal `value`, nullptr when there is none.
  const Enumerator* find(std::uint32_t value) const;
};

struct TypedefDef {
  std::string name;  ///< fully scoped
  std::shared_ptr<const TypeSpec> type;
};

struct ConstDef {
  std::string name;  ///< fully scoped
  std::shared_ptr<const TypeSpec> type;
  std::string value_text;               ///< the expression as written, tokens separated by spaces
  std::optional<std::int64_t> integer;  ///< value of integer (and octet) constants
};

/// Every declaration of one IDL text. Structs, enums, typedefs and constants share
/// one namespace of fully scoped names, written without a leading "::".
/// Lookups also accept a leading "::". Move-only: TypeSpecs point into it.
class TypeTable {
 public:
  TypeTable() = default;
  TypeTable(TypeTable&&) = default;
  TypeTable& operator=(TypeTable&&) = default;
  TypeTable(const TypeTable&) = delete;
  TypeTable& operator=(const TypeTable&) = delete;

  /// nullptr when `name` is not a struct (enum, ...) of the table.
  const StructDef* find_struct(std::string_view name) const;
  const EnumDef* find_enum(std::string_view name) const;
  const TypedefDef* find_typedef(std::string_view name) const;
  const ConstDef* find_const(std::string_view name) const;

  /// The struct `name`; throws std::invalid_argument naming the structs there are.
  const StructDef& get_struct(std::string_view name) const;

  /// Fully scoped names of all structs, in declaration order.
  std::vector<std::string> struct_names() const;

  /// True when any declaration (of any kind) has this fully scoped name.
  bool contains(std::string_view name) const;

  /// Building (used by parse_idl). Each takes a name not yet in the table and
  /// returns the new, table-owned declaration to fill in; throws
  /// std::invalid_argument on a duplicate name.
  StructDef& add_struct(const std::string& name);
  EnumDef& add_enum(const std::string& name);
  TypedefDef& add_typedef(const std::string& name);
  ConstDef& add_const(const std::string& name);

 private:
  enum class DeclKind { kStruct, kEnum, kTypedef, kConst };
  struct Entry {
    DeclKind kind;
    std::size_t index;
  };
  const Entry* find_entry(std::string_view name, DeclKind kind) const;
  void add_entry(const std::string& name, DeclKind kind, std::size_t index);

  std::map<std::string, Entry, std::less<>> index_;
  std::vector<std::unique_ptr<StructDef>> structs_;
  std::vector<std::unique_ptr<EnumDef>> enums_;
  std::vector<std::unique_ptr<TypedefDef>> typedefs_;
  std::vector<std::unique_ptr<ConstDef>> consts_;
};

}  // namespace flisp::introspection

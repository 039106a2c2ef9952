// Parses the IDL subset that fastddsgen 2.3 accepts into a TypeTable, for tools
// that handle any topic from the self-contained IDL text its writer advertises
// (the MCAP "omgidl" schema encoding: includes inlined, no preprocessor lines).
//
// Supported: modules (nested, reopened), structs (with `struct A : B` inheritance
// and forward declarations `struct A;` for recursive sequences), enums (with
// @value), typedefs, const declarations (integer expressions are evaluated, others
// recorded as text), primitives (boolean, char, wchar, octet, int8..uint64 and the
// short/long/unsigned spellings, float, double), string<N>, wstring<N>,
// sequence<T, N>, multi-dimensional arrays, scoped names (`a::B`, `::a::B`,
// relative names resolved through the enclosing modules), // and /* */ comments.
// Lines starting with '#' are skipped. Annotations: @key is recorded on the
// member, @final/@appendable/@mutable/@extensibility(...) on the struct, @value on
// enumerators; other annotations are ignored.
//
// Rejected with an IdlError: @optional members, long double, fixed, any, map,
// union, bitset, bitmask, interfaces and other non-data declarations.
//
// Example:
//   TypeTable types = parse_idl(info.idl_text);
//   const StructDef& cloud = types.get_struct("flisp::msg::PointCloud");
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/introspection/idl_types.h"

namespace flisp::introspection {

/// Malformed or unsupported IDL. what() is "source:line:column: message", e.g.
/// "idl:12:5: expected ';' after member 'x'". Line and column are 1-based; the
/// column counts bytes.
class IdlError : public std::runtime_error {
 public:
  IdlError(const std::string& source, int line, int column, const std::string& message);
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  int line_;
  int column_;
  std::string message_;
};

/// Deepest nesting of modules, sequences and parenthesised constant expressions
/// that parse_idl accepts, so that hostile text cannot exhaust the stack.
constexpr int kMaxIdlNesting = 64;

/// Parses `text` (which names `source` in error messages) into a type table.
/// Any input either parses or throws IdlError; nothing else is thrown except
/// std::bad_alloc.
TypeTable parse_idl(std::string_view text, const std::string& source = "idl");

}  // namespace flisp::introspection

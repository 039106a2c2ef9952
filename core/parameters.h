// Typed component parameters, read from the deployment file and validated as a
// whole before anything starts.
//
// A component's parameters are a plain struct with defaults, units in the
// names, and a declare() that names each field once:
//
//   struct SourceParams {
//     double rate_hz = 10.0;
//     uint32_t points = 1000;
//     std::string frame_id = "lidar";
//     void declare(ParameterDeclaration& d) {
//       d.field("rate_hz", rate_hz, "publish rate [Hz]").range(0.1, 1000.0);
//       d.field("points", points, "points per cloud").range(1, 10000000);
//       d.field("frame_id", frame_id, "frame of the cloud").non_empty();
//     }
//     // Optional: checks across fields; return "" when valid.
//     std::string validate() const { return ""; }
//   };
//
// Every problem of the struct (unknown key, wrong type, value out of range,
// failed validate()) is collected, then thrown as one ConfigError naming the
// component, the field, the value, what is allowed and where it was written.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"

namespace flisp::core {

class ParameterTree;  // config values of one component (YAML inside, see parameter_tree.h)

/// One declared parameter, for `flisp component describe` and docs.
struct ParameterDescription {
  std::string name;
  std::string type;           ///< "bool", "int32", "uint32", "int64", "uint64", "double",
                              ///< "string", "double[]" or "string[]"
  std::string default_value;  ///< as text
  std::string description;
  std::string constraint;     ///< e.g. "in [0.1, 1000]", "one of {a, b}", ""
};

class ParameterDeclaration;

/// Returned by ParameterDeclaration::field to add constraints to that field.
/// Each checks the value just read (not a value that failed to parse) and
/// records its rule in the description; a constraint that does not fit the
/// field's type (range() on a string) throws std::logic_error.
class FieldCheck {
 public:
  /// Value (or, for lists, every element) within [min, max].
  FieldCheck& range(double min, double max);
  /// Value (or every element) > 0.
  FieldCheck& positive();
  /// Strings and lists: not empty.
  FieldCheck& non_empty();
  /// Strings (or every element of a string list): one of the given choices.
  FieldCheck& one_of(const std::vector<std::string>& choices);
  /// Lists: exactly n elements.
  FieldCheck& size(std::size_t n);

 private:
  friend class ParameterDeclaration;
  FieldCheck(ParameterDeclaration* owner, std::size_t index) : owner_(owner), index_(index) {}
  ParameterDeclaration* owner_;
  std::size_t index_;
};

class ParameterDeclaration {
 public:
  /// Reads from `tree` (may be null: defaults only, e.g. for describe).
  /// `component_label` ("component 'x' (type)") starts every problem's text.
  ParameterDeclaration(const ParameterTree* tree, std::string component_label);
  ~ParameterDeclaration();
  ParameterDeclaration(const ParameterDeclaration&) = delete;
  ParameterDeclaration& operator=(const ParameterDeclaration&) = delete;

  /// Declares `value` under `name` and reads it from the tree when present
  /// (problems are kept for finish()); a name declared twice throws std::logic_error.
  FieldCheck field(const std::string& name, bool& value, const std::string& description);
  FieldCheck field(const std::string& name, int32_t& value, const std::string& description);
  FieldCheck field(const std::string& name, uint32_t& value, const std::string& description);
  FieldCheck field(const std::string& name, int64_t& value, const std::string& description);
  FieldCheck field(const std::string& name, uint64_t& value, const std::string& description);
  FieldCheck field(const std::string& name, double& value, const std::string& description);
  FieldCheck field(const std::string& name, std::string& value, const std::string& description);
  FieldCheck field(const std::string& name, std::vector<double>& value,
                   const std::string& description);
  FieldCheck field(const std::string& name, std::vector<std::string>& value,
                   const std::string& description);

  /// Records a cross-field problem of validate(); `where_field` locates it. With no
  /// `where_field`, a message that starts with a declared field's name followed by a
  /// space is located at that field.
  void add_error(const std::string& where_field, const std::string& message);
  /// Throws one ConfigError listing every problem found (unknown keys
  /// included): what() has one "file:line:col: <label>: parameter 'x' = v: rule"
  /// line per problem; where() is the first problem's location. Values must be
  /// plain YAML scalars of the field's type: "abc" is no double, "-3" no
  /// uint32, NaN and infinity are rejected, and a list is no scalar.
  void finish();
  const std::vector<ParameterDescription>& descriptions() const;

 private:
  friend class FieldCheck;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

namespace detail {
template <class P>
auto call_validate(const P& p, int) -> decltype(p.validate()) {
  return p.validate();
}
template <class P>
std::string call_validate(const P&, long) {
  return "";
}
}  // namespace detail

/// Reads and validates P from `tree`; throws ConfigError on any problem.
/// `descriptions`, when given, receives the declared fields (even on error).
template <class P>
P read_parameters(const ParameterTree* tree, const std::string& component_label,
                  std::vector<ParameterDescription>* descriptions = nullptr) {
  P params;
  ParameterDeclaration declaration(tree, component_label);
  params.declare(declaration);
  if (descriptions != nullptr) *descriptions = declaration.descriptions();
  const std::string problem = detail::call_validate(params, 0);
  if (!problem.empty()) declaration.add_error("", problem);
  declaration.finish();
  return params;
}

/// The declared parameters of P with their defaults.
template <class P>
std::vector<ParameterDescription> describe_parameters() {
  P params;
  ParameterDeclaration declaration(nullptr, "");
  params.declare(declaration);
  return declaration.descriptions();
}

}  // namespace flisp::core

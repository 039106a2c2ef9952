// The parameters of one component as written in the deployment file: a YAML
// mapping, kept with its file name so errors can say where a value was written.
// Only core/ includes yaml-cpp; components see this class.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"

namespace YAML {
class Node;
}

namespace flisp::core {

class ParameterTree {
 public:
  /// An empty mapping.
  ParameterTree();
  /// Wraps a YAML mapping node (a null node is an empty mapping); throws
  /// ConfigError if it is neither.
  ParameterTree(const YAML::Node& node, std::string file);
  ParameterTree(const ParameterTree& other);
  ParameterTree& operator=(const ParameterTree& other);
  ~ParameterTree();

  /// Parses YAML text, e.g. from a test: ParameterTree::parse("rate_hz: 5").
  /// Throws ConfigError at the line and column of a syntax error, a duplicate
  /// key (at any depth) or a top level that is not a mapping.
  static ParameterTree parse(const std::string& yaml_text, const std::string& file = "<text>");

  // Keys may be dotted paths into nested mappings: "binning.horizon_m" is the
  // key horizon_m of the mapping under binning (a key containing a dot itself
  // cannot be reached).

  /// Keys of the top-level mapping, or of the mapping at `group` (empty when
  /// `group` is absent or not a mapping).
  std::vector<std::string> keys(const std::string& group = "") const;
  bool has(const std::string& key) const;
  /// Where `key` (or the mapping itself when key is empty or absent) was written.
  SourceLocation location(const std::string& key = "") const;

  /// Scalar as text, nullopt when the key is absent or not a scalar.
  std::optional<std::string> scalar(const std::string& key) const;
  /// Sequence of scalars as text, nullopt when absent or not a sequence of scalars.
  std::optional<std::vector<std::string>> scalar_list(const std::string& key) const;
  /// "scalar", "sequence", "mapping" or "null" for an existing key.
  std::string kind(const std::string& key) const;

  /// The YAML node (for core/ only).
  const YAML::Node& node() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::core

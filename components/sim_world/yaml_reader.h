// Checked reading of a YAML document for the world file reader: maps with
// known keys only and no duplicates, typed values within ranges. Every
// problem throws a WorldError "SOURCE:LINE:COLUMN: KEY.PATH: what is wrong".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace flisp::sim {

/// Where a value came from: the file (or source name) and its key path.
struct YamlPlace {
  std::string source;
  std::string path;  ///< "people[2].radius_m"; empty for the document itself
};

/// A number as messages show it: 0.25, 1e+06.
std::string shown(double value);

[[noreturn]] void fail_at(const YamlPlace& place, const YAML::Mark& mark, const std::string& message);

/// An interval of allowed numbers, with a unit for messages.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  ///< min itself not allowed
  bool max_open = false;
  std::string unit;
  std::string describe() const;  ///< "(0, 50] m"
  bool contains(double value) const;
};

/// A YAML map whose keys are checked against a list of allowed ones.
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, const YAML::Mark& mark, YamlPlace place,
          std::vector<std::string> allowed);

  bool has(const std::string& key) const;
  /// Rejects every present key not in `allowed` (a narrower set than the
  /// constructor's, for maps whose keys depend on one of their values).
  void only(const std::vector<std::string>& allowed, const std::string& what) const;

  double number(const std::string& key, double fallback, const Range& range) const;
  double required_number(const std::string& key, const Range& range) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `choices`; `fallback` empty: required.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;

  /// The value of a present key, its mark and its place, for nested maps and lists.
  const YAML::Node& value(const std::string& key) const;
  YAML::Mark mark(const std::string& key) const;
  YamlPlace place(const std::string& key) const;
  /// A map at `key` (required) with its allowed keys.
  YamlMap map(const std::string& key, std::vector<std::string> allowed) const;
  /// The items of a list at `key` (an absent key: no items).
  std::vector<std::pair<YAML::Node, YamlPlace>> list(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// At the first of `keys` present in the map, else at the map itself.
  [[noreturn]] void fail_at_first(const std::vector<std::string>& keys,
                                  const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };
  const Entry* find(const std::string& key) const;
  const Entry& get(const std::string& key) const;
  double parse_number(const Entry& entry) const;

  YAML::Mark mark_;
  YamlPlace place_;
  std::vector<Entry> entries_;
};

}  // namespace flisp::sim

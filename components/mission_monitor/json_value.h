// A JSON document built in code and rendered pretty (two-space indent, keys in
// the order given, arrays of plain values on one line). Numbers keep six
// significant digits, enough for every figure of the mission summary; NaN and
// infinities, which JSON cannot hold, are null.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flisp::mission {

class Json {
 public:
  static Json number(double value);
  static Json count(std::uint64_t value);
  static Json boolean(bool value);
  static Json text(const std::string& value);
  static Json object();
  static Json array();

  /// Objects: appends `key` (keys are not checked for repeats).
  Json& set(const std::string& key, Json value);
  /// Arrays: appends `value`.
  Json& push(Json value);

  /// The document, ending with a newline.
  std::string render() const;

 private:
  enum class Kind { kScalar, kObject, kArray };
  explicit Json(Kind kind, std::string scalar = {}) : kind_(kind), scalar_(std::move(scalar)) {}
  void render_into(std::string& out, const std::string& indent) const;

  Kind kind_;
  std::string scalar_;             // kScalar: its JSON text
  std::vector<std::string> keys_;  // kObject
  std::vector<Json> values_;       // kObject (same order as keys_) and kArray
};

}  // namespace flisp::mission

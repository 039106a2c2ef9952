// Reads JSON documents (the mission monitor's summary, for its tests and
// `flisp bench mission`) to look fields up:
//   const JsonNode doc = parse_json(text);
//   doc.at("planners.ugv.cycles").number
// A small strict parser (objects, arrays, strings with simple escapes,
// numbers, true/false/null); throws std::runtime_error at the first problem.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace flisp::core {

struct JsonNode {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonNode> elements;
  std::map<std::string, JsonNode> members;

  /// The node at a dotted path of object keys ("a.b.c"); throws naming the
  /// missing key.
  const JsonNode& at(const std::string& path) const;
};

JsonNode parse_json(const std::string& text);

}  // namespace flisp::core

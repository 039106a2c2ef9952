#include "components/sim_world/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "components/sim_world/world_file.h"

namespace flisp::sim {

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string result;
  for (const std::string& word : words) result += (result.empty() ? "" : ", ") + word;
  return result;
}

// How a value that is not what was expected looks, for messages.
std::string described(const YAML::Node& node) {
  if (node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "'" + node.Scalar() + "'";
}

// yaml-cpp counts lines and columns from 0; a value left empty has no useful mark.
bool usable(const YAML::Mark& mark) { return mark.line >= 0 && mark.column >= 0; }

}  // namespace

std::string shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void fail_at(const YamlPlace& place, const YAML::Mark& mark, const std::string& message) {
  std::ostringstream out;
  out << place.source << ':' << (usable(mark) ? mark.line + 1 : 1) << ':'
      << (usable(mark) ? mark.column + 1 : 1) << ": ";
  if (!place.path.empty()) out << place.path << ": ";
  out << message;
  throw WorldError(out.str());
}

std::string Range::describe() const {
  std::string text = (min_open ? "(" : "[") + shown(min) + ", " + shown(max) + (max_open ? ")" : "]");
  return unit.empty() ? text : text + " " + unit;
}

bool Range::contains(double value) const {
  return (min_open ? value > min : value >= min) && (max_open ? value < max : value <= max);
}

YamlMap::YamlMap(const YAML::Node& node, const YAML::Mark& mark, YamlPlace place,
                 std::vector<std::string> allowed)
    : mark_(usable(node.Mark()) && !node.IsNull() ? node.Mark() : mark), place_(std::move(place)) {
  if (!node.IsMap()) fail_here("expected a map, got " + described(node));
  for (const auto& pair : node) {
    const YAML::Node key = pair.first;
    YamlPlace key_place = place_;
    if (!key.IsScalar()) fail_at(key_place, key.Mark(), "a key must be a plain word");
    const std::string name = key.Scalar();
    key_place.path = place_.path.empty() ? name : place_.path + "." + name;
    if (const Entry* first = find(name)) {
      fail_at(key_place, key.Mark(),
              "duplicate key (first at line " + std::to_string(first->key_node.Mark().line + 1) + ")");
    }
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (!known) fail_at(key_place, key.Mark(), "unknown key; allowed: " + joined(allowed));
    entries_.push_back({name, key, pair.second});
  }
}

const YamlMap::Entry* YamlMap::find(const std::string& key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

const YamlMap::Entry& YamlMap::get(const std::string& key) const {
  const Entry* entry = find(key);
  if (entry == nullptr) fail_here("missing key '" + key + "'");
  return *entry;
}

bool YamlMap::has(const std::string& key) const { return find(key) != nullptr; }

void YamlMap::only(const std::vector<std::string>& allowed, const std::string& what) const {
  for (const Entry& entry : entries_) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == entry.key;
    if (!known) {
      fail_at(place(entry.key), entry.key_node.Mark(),
              "not a key of " + what + "; allowed: " + joined(allowed));
    }
  }
}

YamlPlace YamlMap::place(const std::string& key) const {
  return {place_.source, place_.path.empty() ? key : place_.path + "." + key};
}

YAML::Mark YamlMap::mark(const std::string& key) const {
  const Entry& entry = get(key);
  return usable(entry.value.Mark()) && !entry.value.IsNull() ? entry.value.Mark()
                                                            : entry.key_node.Mark();
}

const YAML::Node& YamlMap::value(const std::string& key) const { return get(key).value; }

void YamlMap::fail(const std::string& key, const std::string& message) const {
  fail_at(place(key), mark(key), message);
}

void YamlMap::fail_at_first(const std::vector<std::string>& keys, const std::string& message) const {
  for (const std::string& key : keys) {
    if (has(key)) fail(key, message);
  }
  fail_here(message);
}

void YamlMap::fail_here(const std::string& message) const { fail_at(place_, mark_, message); }

double YamlMap::parse_number(const Entry& entry) const {
  const YAML::Node& node = entry.value;
  // Quoted scalars are strings, even when they look like numbers.
  if (!node.IsScalar() || node.Tag() == "!") {
    fail(entry.key, "expected a number, got " + described(node));
  }
  const std::string& text = node.Scalar();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    fail(entry.key, "expected a number, got " + described(node));
  }
  return value;
}

double YamlMap::number(const std::string& key, double fallback, const Range& range) const {
  return has(key) ? required_number(key, range) : fallback;
}

double YamlMap::required_number(const std::string& key, const Range& range) const {
  const double value = parse_number(get(key));
  if (!range.contains(value)) fail(key, shown(value) + " is out of range; allowed: " + range.describe());
  return value;
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node& node = value(key);
  if (!node.IsScalar()) fail(key, "expected text, got " + described(node));
  return node.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) const {
  if (!has(key) && !fallback.empty()) return fallback;
  const YAML::Node& node = value(key);
  if (node.IsScalar()) {
    for (const std::string& c : choices) {
      if (node.Scalar() == c) return c;
    }
  }
  fail(key, "expected one of " + joined(choices) + ", got " + described(node));
}

YamlMap YamlMap::map(const std::string& key, std::vector<std::string> allowed) const {
  return YamlMap(value(key), mark(key), place(key), std::move(allowed));
}

std::vector<std::pair<YAML::Node, YamlPlace>> YamlMap::list(const std::string& key) const {
  std::vector<std::pair<YAML::Node, YamlPlace>> items;
  if (!has(key)) return items;
  const YAML::Node& node = value(key);
  if (!node.IsSequence()) fail(key, "expected a list, got " + described(node));
  const YamlPlace at = place(key);
  for (std::size_t i = 0; i < node.size(); ++i) {
    items.emplace_back(node[i], YamlPlace{at.source, at.path + "[" + std::to_string(i) + "]"});
  }
  return items;
}

}  // namespace flisp::sim

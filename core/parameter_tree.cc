#include "core/parameter_tree.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <utility>

namespace flisp::core {

namespace {

// yaml-cpp marks are 0-based, -1 when unknown.
SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  return {file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

// yaml-cpp keeps every pair of a mapping but looks keys up by the first one,
// so a repeated key would silently lose a value: reject it (and non-scalar keys).
void check_keys(const YAML::Node& node, const std::string& file) {
  if (node.IsSequence()) {
    for (const YAML::Node& element : node) check_keys(element, file);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& pair : node) {
    if (!pair.first.IsScalar()) {
      throw ConfigError(location_of(pair.first, file), "mapping keys must be plain scalars");
    }
    if (!seen.insert(pair.first.Scalar()).second) {
      throw ConfigError(location_of(pair.first, file),
                        "duplicate key '" + pair.first.Scalar() + "'");
    }
    check_keys(pair.second, file);
  }
}

YAML::Node load(const std::string& yaml_text, const std::string& file) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
}

}  // namespace

struct ParameterTree::Impl {
  YAML::Node node;
  std::string file;
};

ParameterTree::ParameterTree() : impl_(new Impl{YAML::Node(YAML::NodeType::Map), ""}) {}

ParameterTree::ParameterTree(const YAML::Node& node, std::string file)
    : impl_(new Impl{node.IsNull() ? YAML::Node(YAML::NodeType::Map) : node, std::move(file)}) {
  if (!impl_->node.IsMap()) {
    throw ConfigError(location_of(node, impl_->file), "expected a mapping (key: value pairs)");
  }
}

ParameterTree::ParameterTree(const ParameterTree& other) : impl_(new Impl(*other.impl_)) {}

// A new Impl rather than assigning the YAML::Node: yaml-cpp's Node::operator=
// rewrites the node it refers to, which other trees may share.
ParameterTree& ParameterTree::operator=(const ParameterTree& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

ParameterTree::~ParameterTree() = default;

ParameterTree ParameterTree::parse(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = load(yaml_text, file);
  check_keys(root, file);
  return ParameterTree(root, file);
}

namespace {

// A value found by a dotted path, with the key that names it (for its location).
struct Found {
  YAML::Node key;    // undefined for the root
  YAML::Node value;  // undefined when the path does not exist
};

// Walks "a.b.c" through nested mappings without creating anything (a const walk:
// yaml-cpp's non-const operator[] would insert missing keys). Recursive, because
// assigning a YAML::Node would rewrite the node it refers to: every Found is
// copy-constructed, never assigned.
Found find_in(const YAML::Node& key, const YAML::Node& value, const std::string& path,
              std::size_t begin) {
  if (begin > path.size()) return {key, value};
  if (!value.IsMap()) return {YAML::Node(), YAML::Node(YAML::NodeType::Undefined)};
  const std::size_t dot = path.find('.', begin);
  const std::size_t end = dot == std::string::npos ? path.size() : dot;
  const std::string segment = path.substr(begin, end - begin);
  for (const auto& pair : value) {
    if (pair.first.Scalar() == segment) return find_in(pair.first, pair.second, path, end + 1);
  }
  return {YAML::Node(), YAML::Node(YAML::NodeType::Undefined)};
}

Found find(const YAML::Node& root, const std::string& path) {
  if (path.empty()) return {YAML::Node(), root};
  return find_in(YAML::Node(), root, path, 0);
}

}  // namespace

std::vector<std::string> ParameterTree::keys(const std::string& group) const {
  std::vector<std::string> result;
  const YAML::Node value = find(impl_->node, group).value;
  if (!value.IsMap()) return result;
  for (const auto& pair : value) result.push_back(pair.first.Scalar());
  return result;
}

bool ParameterTree::has(const std::string& key) const {
  return find(impl_->node, key).value.IsDefined();
}

SourceLocation ParameterTree::location(const std::string& key) const {
  if (!key.empty()) {
    const Found found = find(impl_->node, key);
    if (found.value.IsDefined()) return location_of(found.key, impl_->file);
  }
  return location_of(impl_->node, impl_->file);
}

std::optional<std::string> ParameterTree::scalar(const std::string& key) const {
  const YAML::Node value = find(impl_->node, key).value;
  if (!value.IsScalar()) return std::nullopt;
  return value.Scalar();
}

std::optional<std::vector<std::string>> ParameterTree::scalar_list(const std::string& key) const {
  const YAML::Node value = find(impl_->node, key).value;
  if (!value.IsSequence()) return std::nullopt;
  std::vector<std::string> result;
  for (const YAML::Node& element : value) {
    if (!element.IsScalar()) return std::nullopt;
    result.push_back(element.Scalar());
  }
  return result;
}

std::string ParameterTree::kind(const std::string& key) const {
  const YAML::Node value = find(impl_->node, key).value;
  switch (value.Type()) {
    case YAML::NodeType::Scalar:
      return "scalar";
    case YAML::NodeType::Sequence:
      return "sequence";
    case YAML::NodeType::Map:
      return "mapping";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Undefined:
      break;
  }
  return "";
}

const YAML::Node& ParameterTree::node() const { return impl_->node; }

}  // namespace flisp::core

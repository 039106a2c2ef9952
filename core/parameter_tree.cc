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

std::vector<std::string> ParameterTree::keys() const {
  std::vector<std::string> result;
  for (const auto& pair : impl_->node) result.push_back(pair.first.Scalar());
  return result;
}

bool ParameterTree::has(const std::string& key) const {
  const YAML::Node& node = impl_->node;
  return node[key].IsDefined();
}

SourceLocation ParameterTree::location(const std::string& key) const {
  if (!key.empty()) {
    for (const auto& pair : impl_->node) {
      if (pair.first.Scalar() == key) return location_of(pair.first, impl_->file);
    }
  }
  return location_of(impl_->node, impl_->file);
}

std::optional<std::string> ParameterTree::scalar(const std::string& key) const {
  const YAML::Node& node = impl_->node;
  const YAML::Node value = node[key];
  if (!value.IsScalar()) return std::nullopt;
  return value.Scalar();
}

std::optional<std::vector<std::string>> ParameterTree::scalar_list(const std::string& key) const {
  const YAML::Node& node = impl_->node;
  const YAML::Node value = node[key];
  if (!value.IsSequence()) return std::nullopt;
  std::vector<std::string> result;
  for (const YAML::Node& element : value) {
    if (!element.IsScalar()) return std::nullopt;
    result.push_back(element.Scalar());
  }
  return result;
}

std::string ParameterTree::kind(const std::string& key) const {
  const YAML::Node& node = impl_->node;
  const YAML::Node value = node[key];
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

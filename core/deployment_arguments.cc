#include "core/deployment_arguments.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "core/parameter_tree.h"

namespace flisp::core {
namespace {

SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  return {file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

bool is_argument_name(const std::string& name) {
  if (name.empty() || !(std::islower(static_cast<unsigned char>(name[0])) || name[0] == '_')) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
           c == '_';
  });
}

// Values are pasted into the YAML text, so they may not contain anything that
// would change its structure (spaces, quotes, brackets, commas, '#').
bool is_safe_value(const std::string& value) {
  return std::all_of(value.begin(), value.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '/' ||
           c == '+' || c == '-' || c == ':';
  });
}

// Where offset `at` of the text is, 1-based.
SourceLocation location_at(const std::string& text, std::size_t at, const std::string& file) {
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t column = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
  return {file, static_cast<int>(line), static_cast<int>(column)};
}

// The text with each ${...} blanked to as many 'x' (a plain scalar anywhere,
// lines and columns unchanged), so the declarations can be read before the
// values are known.
std::string blank_references(std::string text) {
  for (std::size_t at = text.find("${"); at != std::string::npos; at = text.find("${", at)) {
    const std::size_t end = text.find('}', at);
    const std::size_t stop = end == std::string::npos ? at + 2 : end + 1;
    std::fill(text.begin() + static_cast<long>(at), text.begin() + static_cast<long>(stop), 'x');
    at = stop;
  }
  return text;
}

std::string text_of(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (!node.IsScalar()) throw ConfigError(location_of(node, file), path + ": expected a text value");
  return node.Scalar();
}

DeploymentArgument read_argument(const std::string& name, const YAML::Node& spec,
                                 const std::string& file) {
  const std::string path = "arguments." + name;
  DeploymentArgument argument;
  argument.name = name;
  argument.where = location_of(spec, file);
  if (!is_argument_name(name)) {
    throw ConfigError(argument.where, path + ": argument names are lower case letters, digits and _");
  }
  if (!spec.IsMap()) {
    throw ConfigError(argument.where, path + ": expected a mapping {default, help, choices}");
  }
  bool has_default = false;
  for (const auto& pair : spec) {
    const std::string key = pair.first.Scalar();
    if (key == "default") {
      argument.default_value = text_of(pair.second, file, path + ".default");
      has_default = true;
    } else if (key == "help") {
      argument.help = text_of(pair.second, file, path + ".help");
    } else if (key == "choices") {
      if (!pair.second.IsMap() || pair.second.size() == 0) {
        throw ConfigError(location_of(pair.second, file),
                          path + ".choices: expected a mapping of choice: value");
      }
      for (const auto& choice : pair.second) {
        const std::string choice_name = choice.first.Scalar();
        if (!is_argument_name(choice_name)) {
          throw ConfigError(location_of(choice.first, file),
                            path + ".choices: '" + choice_name +
                                "' is not a choice name (lower case letters, digits and _)");
        }
        argument.choices.emplace_back(choice_name,
                                      text_of(choice.second, file, path + ".choices." + choice_name));
      }
    } else {
      throw ConfigError(location_of(pair.first, file),
                        path + ": unknown key '" + key + "'; allowed keys: default, help, choices");
    }
  }
  if (!has_default) throw ConfigError(argument.where, path + ": needs a default");
  argument.value = argument.default_value;
  return argument;
}

DeploymentArgument* find_argument(std::vector<DeploymentArgument>& arguments, const std::string& name) {
  for (DeploymentArgument& argument : arguments) {
    if (argument.name == name) return &argument;
  }
  return nullptr;
}

DeploymentArgument* find_choice(std::vector<DeploymentArgument>& arguments, const std::string& choice) {
  for (DeploymentArgument& argument : arguments) {
    for (const auto& [name, value] : argument.choices) {
      if (name == choice) return &argument;
    }
  }
  return nullptr;
}

std::string choice_names(const DeploymentArgument& argument) {
  std::string names;
  for (const auto& choice : argument.choices) names += (names.empty() ? "" : ", ") + choice.first;
  return names;
}

// Sets the argument from a value given for it (a choice name for choice arguments).
void assign(DeploymentArgument& argument, const std::string& given, const std::string& option,
            const std::string& file) {
  argument.value = given;
  if (argument.choices.empty()) return;
  for (const auto& [name, value] : argument.choices) {
    if (name == given) return;
  }
  throw ConfigError({file, 0, 0}, "option " + option + ": '" + given + "' is not a choice of argument '" +
                                      argument.name + "' (choices: " + choice_names(argument) + ")");
}

std::string declared_names(const std::vector<DeploymentArgument>& arguments) {
  if (arguments.empty()) return "this deployment declares no arguments";
  std::string names;
  for (const DeploymentArgument& argument : arguments) {
    names += (names.empty() ? "--" : ", --") + argument.name;
    for (const auto& choice : argument.choices) names += ", --" + choice.first;
  }
  return "this deployment takes " + names;
}

// What ${name} becomes: the value, or for a choice argument the choice's value.
std::string substituted_value(const DeploymentArgument& argument) {
  for (const auto& [name, value] : argument.choices) {
    if (name == argument.value) return value;
  }
  return argument.value;
}

}  // namespace

std::vector<DeploymentArgument> resolve_arguments(const std::string& yaml_text,
                                                  const std::string& file,
                                                  const std::vector<std::string>& options) {
  const ParameterTree document = ParameterTree::parse(blank_references(yaml_text), file);
  std::vector<DeploymentArgument> arguments;
  const YAML::Node& root = document.node();
  for (const auto& pair : root) {
    if (pair.first.Scalar() != "arguments") continue;
    if (pair.second.IsNull()) break;
    if (!pair.second.IsMap()) {
      throw ConfigError(location_of(pair.second, file), "arguments: expected a mapping of name: {default, help}");
    }
    for (const auto& argument : pair.second) {
      arguments.push_back(read_argument(argument.first.Scalar(), argument.second, file));
    }
  }
  for (DeploymentArgument& argument : arguments) {
    if (!argument.choices.empty()) assign(argument, argument.default_value, "default", file);
  }

  for (std::size_t i = 0; i < options.size(); ++i) {
    const std::string& option = options[i];
    if (option.rfind("--", 0) != 0 || option.size() <= 2) {
      throw ConfigError({file, 0, 0}, "unexpected argument '" + option + "'; " + declared_names(arguments));
    }
    std::string name = option.substr(2);
    std::string value;
    bool has_value = false;
    if (const std::size_t equals = name.find('='); equals != std::string::npos) {
      value = name.substr(equals + 1);
      name.resize(equals);
      has_value = true;
    }
    std::replace(name.begin(), name.end(), '-', '_');
    if (DeploymentArgument* argument = find_argument(arguments, name)) {
      if (!has_value) {
        if (i + 1 >= options.size()) {
          throw ConfigError({file, 0, 0}, "option --" + name + " needs a value (" +
                                              (argument->help.empty() ? "see the deployment" : argument->help) + ")");
        }
        value = options[++i];
      }
      assign(*argument, value, option, file);
    } else if (DeploymentArgument* chosen = find_choice(arguments, name); chosen && !has_value) {
      assign(*chosen, name, option, file);
    } else {
      throw ConfigError({file, 0, 0}, "unknown option " + option + "; " + declared_names(arguments));
    }
  }
  for (const DeploymentArgument& argument : arguments) {
    const std::string value = substituted_value(argument);
    if (!is_safe_value(value)) {
      throw ConfigError(argument.where, "argument '" + argument.name + "' = '" + value +
                                            "': may contain only letters, digits and _ . / + - :");
    }
  }
  return arguments;
}

std::string substitute_arguments(const std::string& yaml_text, const std::string& file,
                                 const std::vector<DeploymentArgument>& arguments) {
  std::string result;
  std::size_t copied = 0;
  for (std::size_t at = yaml_text.find("${"); at != std::string::npos; at = yaml_text.find("${", copied)) {
    const std::size_t end = yaml_text.find('}', at);
    if (end == std::string::npos || yaml_text.find('\n', at) < end) {
      throw ConfigError(location_at(yaml_text, at, file), "'${' without a closing '}' on its line");
    }
    const std::string name = yaml_text.substr(at + 2, end - at - 2);
    const auto argument = std::find_if(arguments.begin(), arguments.end(),
                                       [&](const DeploymentArgument& a) { return a.name == name; });
    if (argument == arguments.end()) {
      throw ConfigError(location_at(yaml_text, at, file),
                        "${" + name + "} names no argument; " + declared_names(arguments));
    }
    result.append(yaml_text, copied, at - copied);
    result += substituted_value(*argument);
    copied = end + 1;
  }
  result.append(yaml_text, copied, std::string::npos);
  return result;
}

std::string describe_arguments(const std::vector<DeploymentArgument>& arguments) {
  std::string text;
  for (const DeploymentArgument& argument : arguments) {
    text += "  --" + argument.name + " VALUE";
    if (!argument.choices.empty()) {
      std::string flags;
      for (const auto& choice : argument.choices) flags += (flags.empty() ? "--" : ", --") + choice.first;
      text += "  (or " + flags + ")";
    }
    text += "\n      " + (argument.help.empty() ? std::string("(no help)") : argument.help) +
            " [default: " + argument.default_value + "]\n";
  }
  return text;
}

}  // namespace flisp::core

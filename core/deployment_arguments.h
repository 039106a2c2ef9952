// Deployment arguments, as ROS 2 launch arguments: a deployment declares named
// values with defaults, uses them as ${name} anywhere in the file, and the
// command line overrides them:
//
//   arguments:
//     world: {default: config/worlds/field_site.yaml, help: world file}
//     pace: {default: fast, choices: {fast: 0, realtime: 1}, help: clock pace}
//   ...
//         params: {world: "${world}", real_time_factor: "${pace}"}
//
//   flisp run mission.yaml --world config/worlds/straight.yaml --realtime
//
// `--NAME VALUE` (or `--NAME=VALUE`) sets an argument; for an argument with
// choices, `--CHOICE` alone selects that choice and ${NAME} becomes the
// choice's value. Substitution is textual, before the file is read, so every
// later error still points at the file's own lines.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"

namespace flisp::core {

struct DeploymentArgument {
  std::string name;
  std::string default_value;  ///< for an argument with choices: the default choice
  std::string help;
  std::vector<std::pair<std::string, std::string>> choices;  ///< choice -> substituted value
  std::string value;          ///< what ${name} became in this load
  SourceLocation where;
};

/// The arguments the text declares (top-level key `arguments`), with the
/// command-line options applied; throws ConfigError naming an option that no
/// argument declares, a missing value, or a choice that does not exist.
std::vector<DeploymentArgument> resolve_arguments(const std::string& yaml_text,
                                                  const std::string& file,
                                                  const std::vector<std::string>& options);

/// The text with every ${name} replaced by its argument's value; throws
/// ConfigError at the line and column of an undeclared name or an unclosed ${.
std::string substitute_arguments(const std::string& yaml_text, const std::string& file,
                                 const std::vector<DeploymentArgument>& arguments);

/// `--name value` lines for `flisp run --help` and friends.
std::string describe_arguments(const std::vector<DeploymentArgument>& arguments);

}  // namespace flisp::core

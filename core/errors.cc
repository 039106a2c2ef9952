#include "core/errors.h"

namespace flisp::core {

std::string SourceLocation::to_string() const {
  std::string text = file;
  if (line > 0) {
    text += (text.empty() ? "" : ":") + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  return text;
}

namespace {
std::string located(const SourceLocation& where, const std::string& message) {
  const std::string prefix = where.to_string();
  return prefix.empty() ? message : prefix + ": " + message;
}
}  // namespace

ConfigError::ConfigError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(located(where, message)), where_(where), message_(message) {}

}  // namespace flisp::core

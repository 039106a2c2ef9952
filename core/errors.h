// Errors thrown for bad user input (config files, parameters, command lines).
#pragma once

#include <stdexcept>
#include <string>

namespace flisp::core {

/// Where in a config file something was written.
struct SourceLocation {
  std::string file;  ///< path as given by the user, empty if not from a file
  int line = 0;      ///< 1-based, 0 if unknown
  int column = 0;    ///< 1-based, 0 if unknown

  /// "file:line:column", or "file", or "" when nothing is known.
  std::string to_string() const;
};

/// A configuration error; what() is "file:line:column: message".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const SourceLocation& where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace flisp::core

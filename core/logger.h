// A component's logger: lines go to stderr with the component's name and to
// the bus as flisp::msg::LogRecord on topic "flisp/log".
#pragma once

#include <sstream>
#include <string>

namespace flisp::core {

enum class LogLevel { kDebug, kInfo, kWarn, kError, kFatal };

class Logger {
 public:
  virtual ~Logger() = default;
  virtual void log(LogLevel level, const std::string& text) = 0;

  void debug(const std::string& text) { log(LogLevel::kDebug, text); }
  void info(const std::string& text) { log(LogLevel::kInfo, text); }
  void warn(const std::string& text) { log(LogLevel::kWarn, text); }
  void error(const std::string& text) { log(LogLevel::kError, text); }
};

/// Builds a line from streamable parts: log.info(cat("got ", n, " points")).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

const char* to_string(LogLevel level);

}  // namespace flisp::core

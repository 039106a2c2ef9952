// Log lines of a process: to stderr as "LEVEL [process/component] text", and
// to DDS as flisp::msg::LogRecord on "flisp/log" once the writer is set.
#pragma once

#include <mutex>
#include <string>

#include "core/clock.h"
#include "core/logger.h"

namespace flisp::core::runtime {

class DdsWriter;

class ProcessLogger {
 public:
  ProcessLogger(std::string host, std::string process, const Clock& clock);
  /// Where LogRecords go (null: stderr only).
  void set_writer(DdsWriter* writer);
  void log(const std::string& component, LogLevel level, const std::string& text);

 private:
  std::string host_;
  std::string process_;
  const Clock& clock_;
  std::mutex mutex_;
  DdsWriter* writer_ = nullptr;
  uint32_t seq_ = 0;
};

/// A component's view: the process logger with the component's name.
class ComponentLogger : public Logger {
 public:
  ComponentLogger(ProcessLogger& process, std::string component)
      : process_(process), component_(std::move(component)) {}
  void log(LogLevel level, const std::string& text) override {
    process_.log(component_, level, text);
  }

 private:
  ProcessLogger& process_;
  std::string component_;
};

}  // namespace flisp::core::runtime

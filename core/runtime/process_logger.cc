#include "core/runtime/process_logger.h"

#include <iostream>
#include <memory>

#include "core/runtime/topic_bus.h"
#include "flisp/msg/log.h"

namespace flisp::core::runtime {

ProcessLogger::ProcessLogger(std::string host, std::string process, const Clock& clock)
    : host_(std::move(host)), process_(std::move(process)), clock_(clock) {}

void ProcessLogger::set_publisher(TopicPublisher* publisher) {
  std::lock_guard<std::mutex> lock(mutex_);
  publisher_ = publisher;
}

void ProcessLogger::log(const std::string& component, LogLevel level, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::cerr << to_string(level) << " [" << process_ << (component.empty() ? "" : "/") << component
            << "] " << text << std::endl;
  if (publisher_ == nullptr) return;
  auto record = std::make_shared<msg::LogRecord>();
  record->header().stamp(to_msg_time(clock_.now()));
  record->header().seq(seq_++);
  record->level(static_cast<msg::LogLevel>(static_cast<int>(level)));
  record->host(host_);
  record->process(process_);
  record->component_name(component);
  record->text(text);
  publisher_->publish(record);
}

}  // namespace flisp::core::runtime

#include "core/runtime/process_logger.h"

#include <iostream>
#include <memory>

#include "core/runtime/dds_domain.h"
#include "flisp/msg/log.h"

namespace flisp::core::runtime {

ProcessLogger::ProcessLogger(std::string host, std::string process, const Clock& clock)
    : host_(std::move(host)), process_(std::move(process)), clock_(clock) {}

void ProcessLogger::set_writer(DdsWriter* writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  writer_ = writer;
}

void ProcessLogger::log(const std::string& component, LogLevel level, const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::cerr << to_string(level) << " [" << process_ << (component.empty() ? "" : "/") << component
            << "] " << text << std::endl;
  if (writer_ == nullptr) return;
  auto record = std::make_unique<msg::LogRecord>();
  record->header().stamp(to_msg_time(clock_.now()));
  record->header().seq(seq_++);
  record->level(static_cast<msg::LogLevel>(static_cast<int>(level)));
  record->host(host_);
  record->process(process_);
  record->component_name(component);
  record->text(text);
  writer_->write(record.get());
}

}  // namespace flisp::core::runtime

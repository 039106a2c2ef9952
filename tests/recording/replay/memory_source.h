// Test doubles of the replay tests: a MessageSource over messages held in
// memory, and a clock the test sets by hand.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "components/recording/message_source.h"
#include "core/clock.h"

namespace flisp::recording::replay::test {

class MemorySource : public MessageSource {
 public:
  MemorySource(std::vector<RecordedTopic> topics, std::vector<RecordedMessage> messages)
      : topics_(std::move(topics)), messages_(std::move(messages)) {
    std::stable_sort(messages_.begin(), messages_.end(),
                     [](const RecordedMessage& a, const RecordedMessage& b) {
                       return a.log_time_ns < b.log_time_ns;
                     });
  }
  const std::vector<RecordedTopic>& topics() const override { return topics_; }
  bool next(RecordedMessage& message) override {
    if (cursor_ >= messages_.size()) return false;
    message = messages_[cursor_++];
    return true;
  }
  void seek(int64_t time_ns) override {
    ++seeks_;
    cursor_ = static_cast<std::size_t>(
        std::lower_bound(messages_.begin(), messages_.end(), time_ns,
                         [](const RecordedMessage& m, int64_t t) { return m.log_time_ns < t; }) -
        messages_.begin());
  }
  int64_t start_time_ns() const override { return messages_.empty() ? 0 : messages_.front().log_time_ns; }
  int64_t end_time_ns() const override { return messages_.empty() ? 0 : messages_.back().log_time_ns; }

  const std::vector<RecordedMessage>& messages() const { return messages_; }
  int seeks() const { return seeks_; }

 private:
  std::vector<RecordedTopic> topics_;
  std::vector<RecordedMessage> messages_;
  std::size_t cursor_ = 0;
  int seeks_ = 0;
};

class ManualClock : public core::Clock {
 public:
  explicit ManualClock(core::TimeNs now = 0, core::ClockMode mode = core::ClockMode::kReal)
      : now_(now), mode_(mode) {}
  core::TimeNs now() const override { return now_; }
  core::ClockMode mode() const override { return mode_; }
  void set(core::TimeNs now) { now_ = now; }
  void advance(core::TimeNs delta) { now_ += delta; }

 private:
  core::TimeNs now_;
  core::ClockMode mode_;
};

inline RecordedMessage message_at(std::size_t topic_index, int64_t log_time_ns,
                                  std::vector<uint8_t> data = {}, int64_t publish_time_ns = -1) {
  RecordedMessage message;
  message.topic_index = topic_index;
  message.log_time_ns = log_time_ns;
  message.publish_time_ns = publish_time_ns < 0 ? log_time_ns : publish_time_ns;
  message.data = std::move(data);
  return message;
}

}  // namespace flisp::recording::replay::test

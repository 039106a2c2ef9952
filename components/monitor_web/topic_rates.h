// Per-topic receive counters and rates for the monitor's /api/health:
// messages, bytes of the converted messages, conversion errors, and the rate
// over the last `window` of arrivals. Thread-safe (handlers record, the HTTP
// thread reads).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace flisp::monitor_web {

struct TopicRate {
  std::string topic;
  uint64_t messages = 0;
  uint64_t conversion_errors = 0;
  double rate_hz = 0.0;       ///< over the arrivals of the last window; 0 with fewer than 2
  double last_age_s = -1.0;   ///< since the newest message; -1 before the first
};

class TopicRates {
 public:
  using Clock = std::chrono::steady_clock;
  explicit TopicRates(std::chrono::duration<double> window = std::chrono::seconds(2)) : window_(window) {}

  void add_topic(const std::string& topic);
  void record(const std::string& topic, Clock::time_point when = Clock::now());
  void record_error(const std::string& topic);
  /// Every added topic, in name order, as of `now`.
  std::vector<TopicRate> snapshot(Clock::time_point now = Clock::now()) const;

 private:
  struct Entry {
    uint64_t messages = 0;
    uint64_t errors = 0;
    std::deque<Clock::time_point> arrivals;  // within the window of the newest
  };
  std::chrono::duration<double> window_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> topics_;
};

}  // namespace flisp::monitor_web

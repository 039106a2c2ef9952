#include "components/monitor_web/topic_rates.h"

namespace flisp::monitor_web {

void TopicRates::add_topic(const std::string& topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  topics_[topic];
}

void TopicRates::record(const std::string& topic, Clock::time_point when) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& e = topics_[topic];
  ++e.messages;
  e.arrivals.push_back(when);
  while (!e.arrivals.empty() && when - e.arrivals.front() > window_) e.arrivals.pop_front();
}

void TopicRates::record_error(const std::string& topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++topics_[topic].errors;
}

std::vector<TopicRate> TopicRates::snapshot(Clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicRate> out;
  for (const auto& [topic, e] : topics_) {
    TopicRate r;
    r.topic = topic;
    r.messages = e.messages;
    r.conversion_errors = e.errors;
    if (!e.arrivals.empty()) {
      r.last_age_s = std::chrono::duration<double>(now - e.arrivals.back()).count();
      // A topic that went quiet has no rate, however fast it was.
      const double span = std::chrono::duration<double>(e.arrivals.back() - e.arrivals.front()).count();
      if (e.arrivals.size() >= 2 && span > 0.0 && r.last_age_s <= window_.count()) {
        r.rate_hz = static_cast<double>(e.arrivals.size() - 1) / span;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace flisp::monitor_web

#include "components/recording/gap_detector.h"

#include <algorithm>
#include <cmath>

namespace flisp::recording {

uint64_t Gap::expected_missing() const {
  if (usual_interval_ns <= 0) return 0;
  const double silence = static_cast<double>(first_after_ns - last_before_ns);
  const double periods = std::round(silence / static_cast<double>(usual_interval_ns));
  return periods > 1.0 ? static_cast<uint64_t>(periods) - 1 : 0;
}

GapDetector::GapDetector(GapOptions options) : options_(options) {}

std::size_t GapDetector::add_topic(const std::string& topic) {
  Topic t;
  t.name = topic;
  topics_.push_back(t);
  return topics_.size() - 1;
}

// The median is not pulled up by the gap itself nor down by the burst of
// repaired samples a reliable writer sends when the link returns.
int64_t GapDetector::usual_interval(const Topic& topic) const {
  const std::size_t n = std::min(topic.count, kWindow);
  std::array<int64_t, kWindow> sorted = topic.intervals;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.begin() + n);
  return sorted[n / 2];
}

int64_t GapDetector::threshold(const Topic& topic) const {
  if (options_.factor <= 0.0 || topic.count < std::max<std::size_t>(options_.min_intervals, 1)) return -1;
  const double scaled = options_.factor * static_cast<double>(usual_interval(topic));
  return std::max(options_.min_gap_ns, static_cast<int64_t>(scaled));
}

Gap GapDetector::gap_of(const Topic& topic, int64_t until_ns, bool resumed) const {
  Gap gap;
  gap.topic = topic.name;
  gap.last_before_ns = topic.last_ns;
  gap.first_after_ns = until_ns;
  gap.resumed = resumed;
  gap.usual_interval_ns = usual_interval(topic);
  return gap;
}

std::optional<Gap> GapDetector::arrived(std::size_t index, int64_t log_time_ns) {
  Topic& topic = topics_.at(index);
  std::optional<Gap> gap;
  if (topic.last_ns >= 0) {
    const int64_t interval = std::max<int64_t>(0, log_time_ns - topic.last_ns);
    const int64_t limit = threshold(topic);
    if (limit >= 0 && interval > limit) {
      gap = gap_of(topic, log_time_ns, true);
    } else {
      // A gap's interval is not the topic's rhythm: it stays out of the window.
      topic.intervals[topic.count % kWindow] = interval;
      ++topic.count;
    }
  }
  topic.last_ns = std::max(topic.last_ns, log_time_ns);
  return gap;
}

std::vector<Gap> GapDetector::open_gaps(int64_t now_ns) const {
  std::vector<Gap> gaps;
  for (const Topic& topic : topics_) {
    const int64_t limit = threshold(topic);
    if (topic.last_ns >= 0 && limit >= 0 && now_ns - topic.last_ns > limit) gaps.push_back(gap_of(topic, now_ns, false));
  }
  return gaps;
}

}  // namespace flisp::recording

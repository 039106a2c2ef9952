#include "core/runtime/clock_skew.h"

#include <algorithm>
#include <cmath>

namespace flisp::core::runtime {

std::optional<ClockSkewChange> ClockSkewMonitor::observe(const std::string& source,
                                                         TimeNs source_ns, TimeNs received_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  Source& s = sources_[source];
  s.samples.emplace_back(received_ns, source_ns - received_ns);
  while (s.samples.size() > std::max<std::size_t>(1, options_.window)) s.samples.pop_front();
  // A burst delivered at once (a writer's history, a queue drained after a
  // stall) is not judged alone: its oldest samples look late by their age.
  const double span_s = ns_to_seconds(s.samples.back().first - s.samples.front().first);
  if (span_s < options_.min_span_s) return std::nullopt;
  TimeNs best = s.samples.front().second;
  for (const auto& sample : s.samples) best = std::max(best, sample.second);
  const double skew_s = ns_to_seconds(best);
  s.estimate_s = skew_s;
  const bool skewed = s.skewed ? std::abs(skew_s) >= options_.threshold_s / 2.0
                               : std::abs(skew_s) > options_.threshold_s;
  if (skewed == s.skewed) return std::nullopt;
  s.skewed = skewed;
  return ClockSkewChange{source, skew_s, skewed};
}

std::map<std::string, double> ClockSkewMonitor::estimates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, double> out;
  for (const auto& [name, s] : sources_) {
    if (s.estimate_s) out[name] = *s.estimate_s;
  }
  return out;
}

}  // namespace flisp::core::runtime

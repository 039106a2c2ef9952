#include "core/runtime/latency_stats.h"

#include <algorithm>

namespace flisp::core::runtime {

void LatencyStats::add(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++period_count_;
  ++total_count_;
  if (samples_.size() < kMaxSamplesPerPeriod) {
    samples_.push_back(seconds);
  } else {
    // Keep a bounded, evenly spread sample: overwrite in round-robin order.
    samples_[period_count_ % kMaxSamplesPerPeriod] = seconds;
  }
}

LatencyStats::Summary LatencyStats::take() {
  std::vector<double> samples;
  Summary summary;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    samples.swap(samples_);
    summary.count = period_count_;
    period_count_ = 0;
  }
  if (samples.empty()) return summary;
  auto quantile = [&samples](double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1));
    std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k),
                     samples.end());
    return samples[k];
  };
  summary.p50_s = quantile(0.50);
  summary.p99_s = quantile(0.99);
  return summary;
}

uint64_t LatencyStats::total_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return total_count_;
}

}  // namespace flisp::core::runtime

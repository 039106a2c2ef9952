// Handler durations over a reporting period, for health messages.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

namespace flisp::core::runtime {

class LatencyStats {
 public:
  struct Summary {
    uint64_t count = 0;  ///< samples in the period
    double p50_s = 0.0;
    double p99_s = 0.0;
  };

  void add(double seconds);
  /// Summary of the samples since the last call, then starts a new period.
  Summary take();
  uint64_t total_count() const;

 private:
  static constexpr std::size_t kMaxSamplesPerPeriod = 4096;
  mutable std::mutex mutex_;
  std::vector<double> samples_;
  uint64_t period_count_ = 0;
  uint64_t total_count_ = 0;
};

}  // namespace flisp::core::runtime

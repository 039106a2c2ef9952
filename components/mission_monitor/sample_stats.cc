#include "components/mission_monitor/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::mission {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void RunningStats::add(double value) {
  if (count_ == 0) {
    min_ = max_ = value;
  } else {
    min_ = std::min(min_, value);
    max_ = std::max(max_, value);
  }
  ++count_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (value - mean_);
}

double RunningStats::mean() const { return count_ == 0 ? kNaN : mean_; }
double RunningStats::std() const {
  return count_ == 0 ? kNaN : std::sqrt(m2_ / static_cast<double>(count_));
}
double RunningStats::min() const { return count_ == 0 ? kNaN : min_; }
double RunningStats::max() const { return count_ == 0 ? kNaN : max_; }

double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return kNaN;
  std::sort(samples.begin(), samples.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(samples.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, samples.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return samples[below] + fraction * (samples[above] - samples[below]);
}

Percentiles percentiles(const std::vector<double>& samples) {
  Percentiles result;
  result.count = samples.size();
  result.median = percentile(samples, 0.5);
  result.p99 = percentile(samples, 0.99);
  result.max = samples.empty() ? kNaN : *std::max_element(samples.begin(), samples.end());
  return result;
}

}  // namespace flisp::mission

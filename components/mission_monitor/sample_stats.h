// Statistics of a stream of samples: running moments (constant memory) and
// percentiles of a kept set. Empty inputs give NaN, never a made-up 0.
#pragma once

#include <cstddef>
#include <vector>

namespace flisp::mission {

/// Count, mean, standard deviation (population), min and max, updated per
/// sample (Welford), so a 100 Hz stream over hours costs nothing to keep.
class RunningStats {
 public:
  void add(double value);
  std::size_t count() const { return count_; }
  double mean() const;  ///< NaN when empty
  double std() const;   ///< NaN when empty
  double min() const;   ///< NaN when empty
  double max() const;   ///< NaN when empty

 private:
  std::size_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
  double min_ = 0.0;
  double max_ = 0.0;
};

/// The q-quantile (0 <= q <= 1) of `samples`, linearly interpolated between
/// the order statistics (q = 0.5: the median); NaN when empty.
double percentile(std::vector<double> samples, double q);

/// Median and 99th percentile with the count and max, as the summary reports latencies.
struct Percentiles {
  std::size_t count = 0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
Percentiles percentiles(const std::vector<double>& samples);

}  // namespace flisp::mission

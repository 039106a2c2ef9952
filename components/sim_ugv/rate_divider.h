// Publishing a stream at a lower rate than the physics step without requiring
// the rates to divide: step k is due when floor(k * rate / step_rate) moves on,
// so any rate up to the step rate comes out right on average and the same
// steps are chosen on every run.
#pragma once

#include <cmath>
#include <cstdint>

namespace flisp::sim {

class RateDivider {
 public:
  RateDivider(double rate_hz, double step_rate_hz) : ratio_(rate_hz / step_rate_hz) {}
  /// Whether step k (0, 1, 2, ...) is due; step 0 always is.
  bool due(uint64_t step) const {
    if (step == 0) return true;
    return std::floor(static_cast<double>(step) * ratio_ + 1e-9) >
           std::floor(static_cast<double>(step - 1) * ratio_ + 1e-9);
  }

 private:
  double ratio_;
};

}  // namespace flisp::sim

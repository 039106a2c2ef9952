// Clock skew between hosts, from the samples other processes write: each
// carries its writer's source timestamp (its host's clock), and the reader
// notes when it arrived by its own. Their difference is the other clock's
// offset minus the transport delay; the delay only ever makes it smaller, so
// the largest difference over the last few samples is the estimate (one
// delayed sample does not fake a skew). No DDS here: the process feeds it its
// health samples (process.cc) and logs the changes.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "core/clock.h"

namespace flisp::core::runtime {

struct ClockSkewOptions {
  double threshold_s = 0.5;   ///< beyond this, the clocks are reported skewed
  std::size_t window = 5;     ///< samples per source the estimate is taken over
  double min_span_s = 0.5;    ///< judged once the window's arrivals span this long
};

/// A source's clock crossed the threshold (skewed) or came back within half of it.
struct ClockSkewChange {
  std::string source;
  double skew_s = 0.0;  ///< source's clock minus ours: positive, theirs is ahead
  bool skewed = false;
};

class ClockSkewMonitor {
 public:
  explicit ClockSkewMonitor(ClockSkewOptions options = {}) : options_(options) {}

  /// A sample from `source` stamped `source_ns` by its clock, received at
  /// `received_ns` by ours. Thread-safe. Returns the change it made, if any.
  std::optional<ClockSkewChange> observe(const std::string& source, TimeNs source_ns,
                                         TimeNs received_ns);
  /// The current estimate per source that has been judged [s]. Thread-safe.
  std::map<std::string, double> estimates() const;
  const ClockSkewOptions& options() const { return options_; }

 private:
  struct Source {
    std::deque<std::pair<TimeNs, TimeNs>> samples;  // (received, source - received)
    std::optional<double> estimate_s;
    bool skewed = false;
  };
  ClockSkewOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, Source> sources_;
};

}  // namespace flisp::core::runtime

// Gaps in a topic's arrivals, from arrival times alone (the recorder does not
// decode messages): a topic that has shown its rhythm and then is silent for
// longer than `factor` times its usual interval (and at least `min_gap_ns`)
// has a gap, reported when its messages resume or when the recording ends.
// A link cut, a stalled writer or a stopped process all look like this.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flisp::recording {

struct GapOptions {
  /// Silence longer than this many usual intervals is a gap (0: no gap detection).
  double factor = 5.0;
  /// ... and at least this long, so that jitter of fast topics is no gap [ns].
  int64_t min_gap_ns = 500'000'000;
  /// Intervals a topic must have shown before silence counts: its rhythm must be known.
  std::size_t min_intervals = 4;
};

struct Gap {
  std::string topic;
  int64_t last_before_ns = 0;  ///< log time of the last message before the silence
  int64_t first_after_ns = 0;  ///< log time of the first message after it, or the end of the recording
  bool resumed = false;        ///< false: the recording ended during the silence
  int64_t usual_interval_ns = 0;  ///< median of the intervals before the gap
  /// Messages the usual rhythm would have brought during the silence.
  uint64_t expected_missing() const;
};

class GapDetector {
 public:
  explicit GapDetector(GapOptions options = {});

  /// A new topic; returns its index for arrived().
  std::size_t add_topic(const std::string& topic);
  /// A message of `topic` arrived at `log_time_ns` (non-decreasing per topic).
  /// Returns the gap it ends, if it ends one.
  std::optional<Gap> arrived(std::size_t topic, int64_t log_time_ns);
  /// Topics silent at `now_ns` for longer than their gap threshold: gaps that
  /// have not ended (resumed = false, first_after_ns = now_ns).
  std::vector<Gap> open_gaps(int64_t now_ns) const;

 private:
  static constexpr std::size_t kWindow = 15;  // recent intervals whose median is the usual one
  struct Topic {
    std::string name;
    int64_t last_ns = -1;
    std::array<int64_t, kWindow> intervals{};
    std::size_t count = 0;  // intervals seen (the window holds the last kWindow)
  };
  int64_t usual_interval(const Topic& topic) const;
  /// Silence beyond which `topic` has a gap; -1 while its rhythm is unknown.
  int64_t threshold(const Topic& topic) const;
  Gap gap_of(const Topic& topic, int64_t until_ns, bool resumed) const;

  GapOptions options_;
  std::vector<Topic> topics_;
};

}  // namespace flisp::recording

// Per-stage wall-clock timing: the one timing utility of the planner, reported in
// the plan's result rather than printed.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace flisp::ugv {

/// How long one stage of one planning cycle took.
struct StageTiming {
  std::string stage;   ///< e.g. "attitude", "binning"
  double duration_ms;  ///< wall clock, milliseconds
};
using StageTimings = std::vector<StageTiming>;

/// Appends {stage, elapsed time} to `timings` when it goes out of scope.
/// @code
///   { ScopedStageTimer timer(plan.timings, "binning"); bins = bin_boundaries(...); }
/// @endcode
class ScopedStageTimer {
 public:
  ScopedStageTimer(StageTimings& timings, const char* stage);
  ~ScopedStageTimer();
  ScopedStageTimer(const ScopedStageTimer&) = delete;
  ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

 private:
  StageTimings& timings_;
  const char* stage_;
  std::chrono::steady_clock::time_point start_;
};

/// Duration of `stage` in `timings`, or a negative value when it is not there.
double stage_duration_ms(const StageTimings& timings, const std::string& stage);

}  // namespace flisp::ugv

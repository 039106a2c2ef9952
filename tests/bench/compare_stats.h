// Summary statistics of `flisp bench compare`'s samples, computed once for the
// Markdown report, the JSON report and the plots.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "tests/bench/compare_run.h"

namespace flisp::bench {

struct Stats {
  std::size_t count = 0;
  double mean = 0.0, stddev = 0.0, min = 0.0, p25 = 0.0, median = 0.0, p75 = 0.0, p99 = 0.0, max = 0.0;
};
Stats stats_of(std::vector<double> values);  ///< all zero when empty

/// One planner over a set of frames.
struct PlannerSummary {
  Stats time_ms, cpu_ms;
  std::size_t frames = 0, usable = 0, success = 0;
  std::map<std::string, std::size_t> statuses;
  /// Over the usable frames only.
  Stats waypoints, length_m, smoothness_rad, tortuosity, lateral_mean_m, min_clearance_m;
  double lateral_max_m = 0.0;
  std::string tightest;  ///< what the smallest clearance was to
  std::map<std::string, double> stage_median_ms;
  double peak_rss_mib = 0.0, rss_rise_mib = 0.0;  ///< maxima over the frames
  /// Share of one core at the OS1's 10 Hz: CPU time per frame / 100 ms.
  double cpu_load_percent = 0.0, cpu_load_std_percent = 0.0;
  double success_percent() const { return frames ? 100.0 * success / frames : 0.0; }
};
PlannerSummary summarize(const std::vector<FrameResult>& frames, int planner);

struct UavSummary {
  Stats time_ms, waypoints, length_m;
  std::map<std::string, std::size_t> statuses;
};
UavSummary summarize_uav(const std::vector<FrameResult>& frames);

/// Median time of `baseline` over median time of FLISP on the same frames.
double speedup(const PlannerSummary& flisp, const PlannerSummary& baseline);
/// The same with the planning thread's CPU time, which a loaded machine does not
/// inflate: there a 1 ms call mostly runs within one time slice while a 10 ms call
/// is preempted, so wall-clock ratios come out far too high.
double cpu_speedup(const PlannerSummary& flisp, const PlannerSummary& baseline);

struct CompareSummary {
  struct Scenario {
    const ScenarioResult* result = nullptr;
    std::array<PlannerSummary, kPlannerCount> planners;
    UavSummary uav;
  };
  std::vector<Scenario> scenarios;
  std::array<PlannerSummary, kPlannerCount> table1_all;  ///< all nine scenarios' frames
  std::array<PlannerSummary, kPlannerCount> tunnel;
  /// Tunnel trials in which every frame of the planner was a success.
  std::array<int, kPlannerCount> tunnel_clean_trials{};
};
CompareSummary summarize(const CompareResults& results);

}  // namespace flisp::bench

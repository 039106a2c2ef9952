#include "tests/bench/compare_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace flisp::bench {

Stats stats_of(std::vector<double> values) {
  Stats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto at = [&](double q) {
    return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())))];
  };
  s.count = values.size();
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.stddev = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  s.p25 = at(0.25);
  s.median = at(0.5);
  s.p75 = at(0.75);
  s.p99 = at(0.99);
  return s;
}

PlannerSummary summarize(const std::vector<FrameResult>& frames, int planner) {
  PlannerSummary out;
  std::vector<double> time, cpu, load, waypoints, length, smoothness, tortuosity, lateral, clearance;
  std::map<std::string, std::vector<double>> stages;
  double tightest = std::numeric_limits<double>::infinity();
  for (const FrameResult& frame : frames) {
    const PlannerSample& s = frame.planners[static_cast<std::size_t>(planner)];
    ++out.frames;
    ++out.statuses[s.status];
    time.push_back(s.time_ms);
    cpu.push_back(s.cpu_ms);
    load.push_back(s.cpu_ms / 100.0 * 100.0);  // ms per 100 ms frame period, in percent
    for (const auto& [stage, ms] : s.stages_ms) stages[stage].push_back(ms);
    out.peak_rss_mib = std::max(out.peak_rss_mib, s.peak_rss_mib);
    out.rss_rise_mib = std::max(out.rss_rise_mib, s.rss_rise_mib);
    if (!s.usable()) continue;
    ++out.usable;
    if (s.success()) ++out.success;
    waypoints.push_back(static_cast<double>(s.waypoints));
    length.push_back(s.length_m);
    smoothness.push_back(s.smoothness_rad);
    if (std::isfinite(s.tortuosity)) tortuosity.push_back(s.tortuosity);
    lateral.push_back(s.truth.lateral_mean_m);
    clearance.push_back(s.truth.min_clearance_m);
    if (s.truth.lateral_max_m > out.lateral_max_m) out.lateral_max_m = s.truth.lateral_max_m;
    if (s.truth.min_clearance_m < tightest) {
      tightest = s.truth.min_clearance_m;
      out.tightest = s.truth.nearest;
    }
  }
  out.time_ms = stats_of(time);
  out.cpu_ms = stats_of(cpu);
  const Stats load_stats = stats_of(load);
  out.cpu_load_percent = load_stats.mean;
  out.cpu_load_std_percent = load_stats.stddev;
  out.waypoints = stats_of(waypoints);
  out.length_m = stats_of(length);
  out.smoothness_rad = stats_of(smoothness);
  out.tortuosity = stats_of(tortuosity);
  out.lateral_mean_m = stats_of(lateral);
  out.min_clearance_m = stats_of(clearance);
  for (const auto& [stage, ms] : stages) out.stage_median_ms[stage] = stats_of(ms).median;
  return out;
}

UavSummary summarize_uav(const std::vector<FrameResult>& frames) {
  UavSummary out;
  std::vector<double> time, waypoints, length;
  for (const FrameResult& frame : frames) {
    ++out.statuses[frame.uav.status];
    time.push_back(frame.uav.time_ms);
    if (frame.uav.waypoints == 0) continue;
    waypoints.push_back(static_cast<double>(frame.uav.waypoints));
    length.push_back(frame.uav.length_m);
  }
  out.time_ms = stats_of(time);
  out.waypoints = stats_of(waypoints);
  out.length_m = stats_of(length);
  return out;
}

double speedup(const PlannerSummary& flisp, const PlannerSummary& baseline) {
  return flisp.time_ms.median > 0.0 ? baseline.time_ms.median / flisp.time_ms.median : 0.0;
}

double cpu_speedup(const PlannerSummary& flisp, const PlannerSummary& baseline) {
  return flisp.cpu_ms.median > 0.0 ? baseline.cpu_ms.median / flisp.cpu_ms.median : 0.0;
}

CompareSummary summarize(const CompareResults& results) {
  CompareSummary out;
  std::vector<FrameResult> all;
  for (const ScenarioResult& scenario : results.scenarios) {
    CompareSummary::Scenario s;
    s.result = &scenario;
    for (int p = 0; p < kPlannerCount; ++p) s.planners[p] = summarize(scenario.frames, p);
    s.uav = summarize_uav(scenario.frames);
    out.scenarios.push_back(std::move(s));
    all.insert(all.end(), scenario.frames.begin(), scenario.frames.end());
  }
  const std::vector<FrameResult>& tunnel = results.tunnel.frames;
  for (int p = 0; p < kPlannerCount; ++p) {
    out.table1_all[p] = summarize(all, p);
    out.tunnel[p] = summarize(tunnel, p);
    std::set<int> failed;
    for (std::size_t i = 0; i < tunnel.size(); ++i) {
      if (!tunnel[i].planners[p].success()) failed.insert(results.tunnel.trial_of_frame[i]);
    }
    out.tunnel_clean_trials[p] = results.tunnel.trials - static_cast<int>(failed.size());
  }
  return out;
}

}  // namespace flisp::bench

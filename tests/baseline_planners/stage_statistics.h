// The planners' benchmarks (hidden "[.benchmark]" test cases): per-frame time by
// stage over repeated frames of a few scans, printed as Markdown tables. Figures
// only, nothing asserted about speed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <iomanip>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "components/baseline_planners/baseline_plan.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::baseline::test {

struct BenchScenario {
  std::string name;
  ugv::test::TunnelScanSpec spec;
};

/// Straight, one person on the axis, a left bend, yawed and off-centre.
inline std::vector<BenchScenario> bench_scenarios() {
  std::vector<BenchScenario> scenarios(4);
  scenarios[0].name = "straight, centred";
  scenarios[1].name = "straight, one person 10 m ahead";
  scenarios[1].spec.people.push_back({10.0, 0.0, 0.25, 1.8});
  scenarios[2].name = "left bend, R 100 m from 5 m";
  scenarios[2].spec.curve_radius_m = 100.0;
  scenarios[2].spec.curve_start_x_m = 5.0;
  scenarios[3].name = "yawed 0.15 rad, 1 m off-centre";
  scenarios[3].spec.yaw_rad = 0.15;
  scenarios[3].spec.lateral_offset_m = 1.0;
  return scenarios;
}

/// Plans `frames` times on each scenario with `plan(scan)` and prints, per
/// scenario, the median / p99 / max of every stage and the statuses and S.
template <class PlanFn>
void print_stage_statistics(const std::string& title, std::size_t frames, PlanFn plan,
                            std::ostream& out) {
  out << "\n### " << title << " (" << frames << " frames per scenario)\n\n"
      << "| scenario | stage | median ms | p99 ms | max ms |\n|---|---|---|---|---|\n";
  for (const BenchScenario& scenario : bench_scenarios()) {
    const ugv::test::TunnelScan scan = ugv::test::make_tunnel_scan(scenario.spec);
    std::map<std::string, std::vector<double>> by_stage;
    std::vector<std::string> order;
    std::map<std::string, std::size_t> statuses;
    double smoothness = 0.0;
    for (std::size_t frame = 0; frame < frames; ++frame) {
      const BaselinePlan result = plan(scan);
      ++statuses[ugv::to_string(result.status)];
      smoothness += result.smoothness_rad / static_cast<double>(frames);
      for (const auto& timing : result.timings) {
        if (by_stage.count(timing.stage) == 0) order.push_back(timing.stage);
        by_stage[timing.stage].push_back(timing.duration_ms);
      }
    }
    for (const std::string& stage : order) {
      std::vector<double>& t = by_stage[stage];
      std::sort(t.begin(), t.end());
      const auto at = [&t](double q) {
        return t[std::min(t.size() - 1, static_cast<std::size_t>(q * t.size()))];
      };
      out << "| " << scenario.name << " | " << stage << std::fixed << std::setprecision(3) << " | "
          << at(0.5) << " | " << at(0.99) << " | " << t.back() << " |\n";
    }
    out << "| " << scenario.name << " | statuses:";
    for (const auto& [status, count] : statuses) out << " " << status << " " << count;
    out << ", mean S " << std::setprecision(2) << smoothness << " rad | | | |\n";
  }
}

}  // namespace flisp::baseline::test

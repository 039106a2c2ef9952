#include "tests/bench/ugv_bench.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "components/ugv_planner/ugv_planner.h"
#include "tests/bench/bench_machine.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::bench {

namespace {

using ugv::test::TunnelScan;
using ugv::test::TunnelScanSpec;

constexpr std::size_t kBlockFrames = 50;   // consecutive frames of one scenario
constexpr std::size_t kWarmupFrames = 500;  // before the heap baseline is taken
constexpr double kMedianTargetMs = 0.5;
constexpr double kP99TargetMs = 2.0;
// The paper's UGV planner: 3.5 to 8.8 ms per frame in simulation (i7-12700, OS1-64).
constexpr double kPaperFastestMs = 3.5;
constexpr double kPaperSlowestMs = 8.8;

struct Scenario {
  std::string name;
  TunnelScan scan;
};

std::vector<Scenario> make_scenarios() {
  std::vector<Scenario> scenarios;
  const auto add = [&scenarios](const std::string& name, const TunnelScanSpec& spec) {
    scenarios.push_back({name, ugv::test::make_tunnel_scan(spec)});
  };
  TunnelScanSpec straight;
  add("straight, centred", straight);
  TunnelScanSpec yawed;
  yawed.yaw_rad = 0.15;
  yawed.lateral_offset_m = 1.0;
  yawed.roll_rad = -0.05;
  add("straight, yawed 0.15 rad, 1 m off-centre", yawed);
  TunnelScanSpec left;
  left.curve_start_x_m = 10.0;
  left.curve_radius_m = 200.0;
  add("left bend, R 200 m from 10 m", left);
  TunnelScanSpec right;
  right.curve_radius_m = 150.0;
  right.curve_left = false;
  add("right bend, R 150 m", right);
  TunnelScanSpec person;
  person.people.push_back({12.0, 0.3});
  add("straight, one person ahead", person);
  TunnelScanSpec people;
  people.people = {{10.0, 1.5}, {18.0, -0.5}, {26.0, 2.5}};
  add("straight, three people", people);
  TunnelScanSpec curved_person = left;
  curved_person.people.push_back({15.0, 0.0});
  add("left bend, one person", curved_person);
  TunnelScanSpec water;
  water.holes = {{4.0, 14.0, -3.0, 3.0}, {25.0, 32.0, -1.0, 4.0}};
  water.range_noise_m = 0.02;
  water.dropout_probability = 0.1;
  add("water holes, 2 cm noise, 10 % dropouts", water);
  return scenarios;
}

struct Series {
  std::vector<double> ms;
  // Capacity for the whole run up front, so the benchmark's own bookkeeping does
  // not show as heap growth.
  explicit Series(std::size_t capacity = 0) { ms.reserve(capacity); }
  void add(double value) { ms.push_back(value); }
  // Nearest-rank quantile of a sorted copy.
  double quantile(double q) const {
    if (ms.empty()) return 0.0;
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const auto rank = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(rank, sorted.size() - 1)];
  }
  double max() const { return ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()); }
};

std::size_t heap_in_use_bytes() { return mallinfo2().uordblks; }

std::size_t peak_rss_kib() {
  const std::string line = read_first_line("/proc/self/status", "VmHWM");
  return static_cast<std::size_t>(std::strtoull(line.c_str(), nullptr, 10));
}

std::string ms(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

}  // namespace

bool run_ugv_bench(const UgvBenchOptions& options, std::ostream& out) {
  out << "# bench ugv: FLISP UGV planner, one thread, " << options.frames << " frames\n\n"
      << "- date: " << utc_now() << "\n- machine: " << machine_text()
      << "\n- load average at start: " << read_first_line("/proc/loadavg") << "\n";
  const std::vector<Scenario> scenarios = make_scenarios();
  out << "- frames: " << scenarios.size() << " synthetic scans of "
      << scenarios.front().scan.rows << " x " << scenarios.front().scan.cols
      << " points (tests/ugv_planner/tunnel_scan.h), " << kBlockFrames
      << " consecutive frames of each in turn\n\n";

  ugv::UgvPlanner planner{ugv::UgvPlannerParams{}};
  std::vector<std::string> stage_order;
  std::map<std::string, Series> stages;
  std::vector<Series> per_scenario;
  for (std::size_t s = 0; s < scenarios.size(); ++s) per_scenario.emplace_back(options.frames);
  std::vector<std::map<std::string, std::size_t>> statuses(scenarios.size());
  std::size_t heap_after_warmup = 0;

  const std::size_t total_frames = kWarmupFrames + options.frames;
  for (std::size_t frame = 0; frame < total_frames; ++frame) {
    if (options.cancelled && options.cancelled()) return false;
    if (frame == kWarmupFrames) {
      // Warm-up timings are dropped; their series keep their capacity, so every
      // allocation of the benchmark itself precedes the heap baseline.
      for (auto& [stage, series] : stages) series.ms.clear();
      for (Series& series : per_scenario) series.ms.clear();
      for (auto& counts : statuses) {
        for (auto& [status, count] : counts) count = 0;
      }
      heap_after_warmup = heap_in_use_bytes();
    }
    const std::size_t s = (frame / kBlockFrames) % scenarios.size();
    const TunnelScan& scan = scenarios[s].scan;
    const ugv::UgvPlan plan = planner.plan(scan.view(), scan.specific_force_mps2());
    for (const ugv::StageTiming& timing : plan.timings) {
      auto stage = stages.find(timing.stage);
      if (stage == stages.end()) {
        stage_order.push_back(timing.stage);
        stage = stages.emplace(timing.stage, Series(options.frames)).first;
      }
      stage->second.add(timing.duration_ms);
    }
    per_scenario[s].add(ugv::stage_duration_ms(plan.timings, "total"));
    ++statuses[s][ugv::to_string(plan.status)];
  }
  const std::size_t heap_at_end = heap_in_use_bytes();

  // "total" last; the rest in pipeline order.
  stage_order.erase(std::remove(stage_order.begin(), stage_order.end(), "total"),
                    stage_order.end());
  stage_order.push_back("total");
  out << "## Per stage (all frames)\n\n| stage | median ms | p99 ms | max ms |\n|---|---|---|---|\n";
  for (const std::string& stage : stage_order) {
    const Series& series = stages.at(stage);
    out << "| " << stage << " | " << ms(series.quantile(0.5)) << " | " << ms(series.quantile(0.99))
        << " | " << ms(series.max()) << " |\n";
  }
  out << "\n## Per scenario\n\n| scenario | frames | median ms | p99 ms | statuses |\n"
      << "|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    std::string status_text;
    for (const auto& [status, count] : statuses[s]) {
      if (count == 0) continue;
      status_text += (status_text.empty() ? "" : ", ") + status + " " + std::to_string(count);
    }
    out << "| " << scenarios[s].name << " | " << per_scenario[s].ms.size() << " | "
        << ms(per_scenario[s].quantile(0.5)) << " | " << ms(per_scenario[s].quantile(0.99)) << " | "
        << status_text << " |\n";
  }

  const Series& total = stages.at("total");
  const double median = total.quantile(0.5);
  const double p99 = total.quantile(0.99);
  const long long growth =
      static_cast<long long>(heap_at_end) - static_cast<long long>(heap_after_warmup);
  // A leak of even one byte a frame would show as growth of at least `frames` bytes.
  const bool no_growth = growth < static_cast<long long>(options.frames);
  out << "\n## Memory\n\n- peak RSS: " << peak_rss_kib() / 1024.0 << " MiB (VmHWM, includes the "
      << scenarios.size() << " scans)\n- heap in use after " << kWarmupFrames
      << " warm-up frames: " << heap_after_warmup << " B; after " << options.frames
      << " more: " << heap_at_end << " B; growth " << growth << " B\n";
  out << "\n## Targets\n\n| target | measured | |\n|---|---|---|\n"
      << "| median <= " << kMedianTargetMs << " ms | " << ms(median) << " ms | "
      << (median <= kMedianTargetMs ? "PASS" : "MISS") << " |\n"
      << "| p99 <= " << kP99TargetMs << " ms | " << ms(p99) << " ms | "
      << (p99 <= kP99TargetMs ? "PASS" : "MISS") << " |\n"
      << "| no heap growth over " << options.frames << " frames | " << growth << " B | "
      << (no_growth ? "PASS" : "MISS") << " |\n";
  out << "\nThe paper's planner: " << kPaperFastestMs << " to " << kPaperSlowestMs
      << " ms per frame (i7-12700, simulation); the median here is " << ms(kPaperFastestMs / median)
      << " to " << ms(kPaperSlowestMs / median)
      << " times faster (different machines: a ratio against the paper's figures, not a "
         "same-run baseline).\n\nbench ugv: complete, "
      << stage_order.size() << " stages, " << scenarios.size() << " scenarios\n";
  return true;
}

}  // namespace flisp::bench

#include "apps/flisp/uav_bench.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/flisp/number_option.h"
#include "components/uav_planner/lintel_memory.h"
#include "components/uav_planner/uav_planner.h"
#include "tests/bench/bench_machine.h"
#include "tests/uav_planner/sim_frames.h"

namespace flisp::apps {

namespace {

using Clock = std::chrono::steady_clock;

const char* kUsage =
    "usage: flisp bench uav [--frames N] [--no-centreline] [--lintel-memory] [--dump FILE]\n"
    "  the FLISP UAV planner on one thread over simulated OS1-64 sweeps (64 x 1024) of six\n"
    "  worlds (straight, people, left turn, consecutive curves, sluice gate both ways), four\n"
    "  stations each, with the UGV planner's path and tunnel centreline on each sweep (made\n"
    "  before timing). Prints per-cycle median, p99 and max, the per-stage medians,\n"
    "  per-scenario medians and statuses, and PASS/MISS for a median <= 0.1 ms.\n"
    "options:\n"
    "  --frames N       planning cycles measured, round robin over the sweeps (default 5000),\n"
    "                   after 200 warm-up cycles. World files from the working directory or\n"
    "                   $FLISP_SOURCE_DIR.\n"
    "  --no-centreline  P_h from the UGV path (no centreline given), to compare with builds\n"
    "                   that predate the centreline input\n"
    "  --lintel-memory  each cycle also recalls the lintel points of the earlier cycles of its\n"
    "                   scenario into the sweep and remembers the sweep's own (a LintelMemory\n"
    "                   per scenario, the sweeps' poses as odometry, 0.1 s a cycle), timed\n"
    "  --dump FILE      also writes every measured cycle's plan to FILE (status, reason, counts,\n"
    "                   clearance, gate and every waypoint to 17 digits), untimed: two builds\n"
    "                   plan identically when their dumps are equal\n";

constexpr double kTargetMedianMs = 0.1;
constexpr int kWarmupCycles = 200;

struct Scenario {
  const char* name;
  const char* world;
  double first_station_m;  // the four sweeps: first + 0, 3, 6, 9 m along the heading
  bool reverse;            // facing back towards station 0
};

const Scenario kScenarios[] = {
    {"straight", "config/worlds/straight.yaml", 20.0, false},
    {"people", "config/worlds/straight_several_people.yaml", 20.0, false},
    {"left turn", "config/worlds/left_turn.yaml", 20.0, false},
    {"consecutive curves", "config/worlds/consecutive_curves.yaml", 20.0, false},
    {"sluice gate", "config/worlds/sluice_gate.yaml", 36.0, false},
    {"sluice gate reverse", "config/worlds/sluice_gate_reverse.yaml", 84.0, true},
};

struct Sweep {
  std::size_t scenario;
  uav::test::SimWorld::Frame frame;
};

std::string world_path(const std::string& relative) {
  if (std::ifstream(relative).good()) return relative;
  return uav::test::source_path(relative);
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()))];
}

// One cycle's plan as text, every number to 17 significant digits.
void dump_plan(std::ostream& out, uint64_t cycle, const uav::UavPlan& plan) {
  out << std::setprecision(17) << "cycle " << cycle << " " << uav::to_string(plan.status) << " | "
      << plan.reason << "\n  corridor " << plan.corridor_points << " neighbours " << plan.neighbour_points
      << " non_finite " << plan.non_finite_points << " remembered " << plan.remembered_points
      << " truncated_at " << plan.truncated_at_m << " clearance " << plan.optimizer.min_clearance_m
      << " moves " << plan.optimizer.moves << " sweeps " << plan.optimizer.sweeps << "\n  gate "
      << plan.gate.lintel_points << " " << plan.gate.dived_waypoints << " " << plan.gate.lowest_lintel_height_m
      << " " << plan.gate.lowest_waypoint_height_m << " " << plan.gate.first_station_m << " "
      << plan.gate.last_station_m << " lintel points " << plan.lintel_points_m.size() << "\n";
  for (const Eigen::Vector3d& w : plan.path_m) out << "  " << w.x() << " " << w.y() << " " << w.z() << "\n";
}

std::string fixed(double value, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

int run(uint64_t frames, bool centreline, bool lintel_memory, const std::string& dump_path) {
  std::ofstream dump;
  if (!dump_path.empty()) {
    dump.open(dump_path);
    if (!dump) throw std::runtime_error("cannot write " + dump_path);
  }
  std::vector<Sweep> sweeps;
  for (std::size_t s = 0; s < std::size(kScenarios); ++s) {
    const Scenario& scenario = kScenarios[s];
    const uav::test::SimWorld world(world_path(scenario.world));
    for (int k = 0; k < 4; ++k) {
      const double station = scenario.first_station_m + (scenario.reverse ? -3.0 : 3.0) * k;
      sweeps.push_back({s, world.scan(station, scenario.reverse ? M_PI : 0.0, 1 + k)});
    }
  }
  const uav::UavPlannerParams params;
  uav::UavPlanner planner(params);
  const std::vector<Eigen::Vector3d> none;
  const std::vector<Eigen::Vector3f> nothing_remembered;
  std::vector<uav::LintelMemory> memories(std::size(kScenarios),
                                          uav::LintelMemory(uav::LintelMemoryParams{}));
  std::vector<double> total_ms;
  std::map<std::string, std::vector<double>> stage_ms;
  std::vector<std::string> stage_order;
  std::vector<std::vector<double>> scenario_ms(std::size(kScenarios));
  std::vector<std::map<std::string, int>> scenario_status(std::size(kScenarios));
  // The two stages that dominate, per scenario.
  std::vector<std::vector<double>> scenario_corridor_ms(std::size(kScenarios));
  std::vector<std::vector<double>> scenario_optimise_ms(std::size(kScenarios));
  for (uint64_t i = 0; i < frames + kWarmupCycles; ++i) {
    const Sweep& sweep = sweeps[i % sweeps.size()];
    const ugv::CloudView view = sweep.frame.view();
    uav::LintelMemory& memory = memories[sweep.scenario];
    const Eigen::Isometry3d& odom_from_lidar = sweep.frame.world_from_lidar;
    const double time_s = 0.1 * static_cast<double>(i);
    const auto start = Clock::now();
    const uav::UavPlan plan =
        planner.plan(sweep.frame.ugv.path_m, centreline ? sweep.frame.ugv.centreline_m : none, view,
                     Eigen::Vector3d::UnitZ(),
                     lintel_memory ? memory.recall(odom_from_lidar, time_s) : nothing_remembered);
    if (lintel_memory) memory.remember(plan.lintel_points_m, odom_from_lidar, time_s);
    const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (i < kWarmupCycles) continue;
    if (dump.is_open()) dump_plan(dump, i, plan);
    total_ms.push_back(elapsed);
    scenario_ms[sweep.scenario].push_back(elapsed);
    ++scenario_status[sweep.scenario][uav::to_string(plan.status)];
    for (const ugv::StageTiming& t : plan.timings) {
      if (t.stage == "total") continue;
      if (!stage_ms.count(t.stage)) stage_order.push_back(t.stage);
      stage_ms[t.stage].push_back(t.duration_ms);
      if (t.stage == "corridor") scenario_corridor_ms[sweep.scenario].push_back(t.duration_ms);
      if (t.stage == "optimise") scenario_optimise_ms[sweep.scenario].push_back(t.duration_ms);
    }
  }

  std::ifstream loadavg("/proc/loadavg");
  std::string load1, load5, load15;
  loadavg >> load1 >> load5 >> load15;
  const double median = quantile(total_ms, 0.5);
  std::cout << "# flisp bench uav\n\n- " << bench::utc_now() << ", " << bench::machine_text()
            << ", load average " << load1 << " " << load5 << " " << load15 << "\n- "
            << sweeps.size() << " simulated OS1-64 sweeps (" << std::size(kScenarios)
            << " worlds x 4 stations), " << frames << " cycles on one thread after "
            << kWarmupCycles << " warm-up cycles; per cycle: uav::UavPlanner::plan() on the UGV "
            << "planner's path" << (centreline ? ", its centreline" : " (no centreline)")
            << " and the sweep"
            << (lintel_memory ? ", with the lintel points remembered (recall and remember timed)"
                              : "")
            << "\n\n"
            << "| measure | median | p99 | max |\n|---|---|---|---|\n"
            << "| cycle | " << fixed(median, 4) << " ms | " << fixed(quantile(total_ms, 0.99), 4)
            << " ms | " << fixed(*std::max_element(total_ms.begin(), total_ms.end()), 4) << " ms |\n";
  for (const std::string& stage : stage_order) {
    const std::vector<double>& v = stage_ms[stage];
    std::cout << "| " << stage << " | " << fixed(quantile(v, 0.5), 4) << " ms | "
              << fixed(quantile(v, 0.99), 4) << " ms | "
              << fixed(*std::max_element(v.begin(), v.end()), 4) << " ms |\n";
  }
  std::cout << "\n| scenario | median | p99 | corridor median | optimise median | statuses |\n"
            << "|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < std::size(kScenarios); ++s) {
    std::string statuses;
    for (const auto& [status, count] : scenario_status[s]) {
      statuses += (statuses.empty() ? "" : ", ") + status + " " + std::to_string(count);
    }
    std::cout << "| " << kScenarios[s].name << " | " << fixed(quantile(scenario_ms[s], 0.5), 4)
              << " ms | " << fixed(quantile(scenario_ms[s], 0.99), 4) << " ms | "
              << fixed(quantile(scenario_corridor_ms[s], 0.5), 4) << " ms | "
              << fixed(quantile(scenario_optimise_ms[s], 0.5), 4) << " ms | " << statuses
              << " |\n";
  }
  std::cout << "\n## Target\n\n| target | measured | |\n|---|---|---|\n"
            << "| median <= " << kTargetMedianMs << " ms per cycle | " << fixed(median, 4)
            << " ms | " << (median <= kTargetMedianMs ? "PASS" : "MISS") << " |\n\n"
            << "bench uav: complete, " << frames << " cycles, " << std::size(kScenarios)
            << " scenarios\n";
  return kExitOk;
}

}  // namespace

int uav_bench(const Args& args) {
  uint64_t frames = 5000;
  bool centreline = true;
  bool lintel_memory = false;
  std::string dump_path;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::cout << kUsage;
      return kExitOk;
    } else if (args[i] == "--no-centreline") {
      centreline = false;
    } else if (args[i] == "--lintel-memory") {
      lintel_memory = true;
    } else if (args[i] == "--dump" && i + 1 < args.size()) {
      dump_path = args[++i];
    } else if (args[i] == "--frames" && i + 1 < args.size()) {
      const std::string& text = args[++i];
      if (!parse_number(text, 100'000'000, frames) || frames < 1) {
        std::cerr << "flisp bench: --frames '" << text << "' must be an integer 1..100000000\n";
        return kExitUsage;
      }
    } else {
      std::cerr << "flisp bench: unexpected argument '" << args[i] << "'\n\n" << kUsage;
      return kExitUsage;
    }
  }
  try {
    return run(frames, centreline, lintel_memory, dump_path);
  } catch (const std::exception& error) {
    std::cerr << "flisp bench uav: " << error.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace flisp::apps

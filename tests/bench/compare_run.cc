#include "tests/bench/compare_run.h"

#include <malloc.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "components/baseline_planners/astar_planner.h"
#include "components/baseline_planners/rrt_planner.h"
#include "components/path_metrics/path_metrics.h"
#include "components/uav_planner/uav_planner.h"
#include "components/ugv_planner/ugv_planner.h"
#include "tests/bench/bench_machine.h"

namespace flisp::bench {

namespace {

using Clock = std::chrono::steady_clock;

// Tunnel frames (of the first trial) whose planner calls are repeated to measure memory.
constexpr int kMemoryProbeFrames = 5;

const Eigen::Vector3d kLevelSpecificForce(0.0, 0.0, 9.81);  // the sim vehicle stands level

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// VmRSS or VmHWM of this process in MiB (0 when unreadable).
double status_mib(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  }
  return 0.0;
}

// Resets VmHWM to the current RSS (Linux clear_refs "5"), so the peak after a
// call is that call's own.
bool reset_peak_rss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

struct Planners {
  explicit Planners(double rrt_budget_s) : flisp(ugv::UgvPlannerParams{}), uav(uav::UavPlannerParams{}) {
    rrt.max_planning_time_s = rrt_budget_s;
  }
  ugv::UgvPlanner flisp;
  uav::UavPlanner uav;
  baseline::AstarPlannerParams astar;
  baseline::RrtPlannerParams rrt;
};

// Times `call`: wall clock and this thread's CPU time.
template <class Call>
void timed(PlannerSample& sample, Call&& call) {
  const double cpu_start = thread_cpu_ms();
  const auto start = Clock::now();
  call();
  sample.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  sample.cpu_ms = thread_cpu_ms() - cpu_start;
}

// A call's own peak memory, untimed: malloc_trim returns to the system what
// earlier calls freed (glibc keeps it otherwise, and a call reusing it would
// show no rise), then the peak RSS, reset to the RSS before the call, rises by
// what the call allocated and touched.
template <class Call>
void peak_memory(PlannerSample& sample, Call&& call) {
  malloc_trim(0);
  if (!reset_peak_rss()) return;
  const double rss_before = status_mib("VmRSS");
  call();
  sample.peak_rss_mib = status_mib("VmHWM");
  sample.rss_rise_mib = std::max(0.0, sample.peak_rss_mib - rss_before);
}

void describe_path(PlannerSample& sample, const std::vector<Eigen::Vector3d>& path,
                   const ugv::StageTimings& timings, const CompareWorld& world, const SimFrame& frame) {
  for (const ugv::StageTiming& t : timings) sample.stages_ms[t.stage] = t.duration_ms;
  if (!sample.usable()) return;
  sample.waypoints = path.size();
  sample.length_m = metrics::path_length(path);
  sample.smoothness_rad = metrics::path_smoothness(path);
  sample.tortuosity = metrics::path_tortuosity(path);
  sample.truth = world.measure(path, frame);
}

std::vector<Eigen::Vector2d> plan_view(const std::vector<Eigen::Vector3d>& path, const SimFrame& frame) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : path) out.push_back((frame.world_from_lidar * p).head<2>());
  return out;
}

FrameResult plan_frame(Planners& planners, const CompareWorld& world, const SimFrame& frame,
                       const FramePose& pose, bool probe_memory, PlotTrial* plot) {
  FrameResult result;
  result.world = world.name();
  result.pose = pose;
  const ugv::CloudView view = frame.view();

  ugv::UgvPlan flisp_plan;
  planners.flisp.reset();  // frames are independent: no step-loss history across them
  PlannerSample& f = result.planners[kFlisp];
  timed(f, [&] { flisp_plan = planners.flisp.plan(view, kLevelSpecificForce); });
  f.status = ugv::to_string(flisp_plan.status);
  f.reason = flisp_plan.reason;
  describe_path(f, flisp_plan.path_m, flisp_plan.timings, world, frame);

  baseline::BaselinePlan astar_plan;
  PlannerSample& a = result.planners[kAstar];
  timed(a, [&] { astar_plan = baseline::plan_astar(view, kLevelSpecificForce, planners.astar); });
  a.status = ugv::to_string(astar_plan.status);
  a.reason = astar_plan.reason;
  describe_path(a, astar_plan.path_m, astar_plan.timings, world, frame);

  baseline::BaselinePlan rrt_plan;
  planners.rrt.seed = pose.seed;
  PlannerSample& r = result.planners[kRrtStar];
  timed(r, [&] { rrt_plan = baseline::plan_informed_rrt_star(view, kLevelSpecificForce, planners.rrt); });
  r.status = ugv::to_string(rrt_plan.status);
  r.reason = rrt_plan.reason;
  describe_path(r, rrt_plan.path_m, rrt_plan.timings, world, frame);

  // The UAV planner on FLISP's path and centreline, as in the mission.
  const auto start = Clock::now();
  const uav::UavPlan uav_plan = planners.uav.plan(flisp_plan.path_m, flisp_plan.centreline_m, view, Eigen::Vector3d::UnitZ());
  result.uav.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  result.uav.status = uav::to_string(uav_plan.status);
  result.uav.waypoints = uav_plan.path_m.size();
  result.uav.length_m = metrics::path_length(uav_plan.path_m);

  if (probe_memory) {  // the same calls again, after the timed ones
    planners.flisp.reset();
    peak_memory(f, [&] { planners.flisp.plan(view, kLevelSpecificForce); });
    peak_memory(a, [&] { baseline::plan_astar(view, kLevelSpecificForce, planners.astar); });
    peak_memory(r, [&] { baseline::plan_informed_rrt_star(view, kLevelSpecificForce, planners.rrt); });
  }
  if (plot != nullptr) {
    plot->vehicle = frame.world_from_lidar.translation().head<2>();
    plot->paths[kFlisp] = plan_view(flisp_plan.path_m, frame);
    plot->paths[kAstar] = plan_view(astar_plan.path_m, frame);
    plot->paths[kRrtStar] = plan_view(rrt_plan.path_m, frame);
    plot->uav_path = plan_view(uav_plan.path_m, frame);
  }
  return result;
}

double uniform(std::mt19937_64& rng, double from, double to) {
  return std::uniform_real_distribution<double>(from, to)(rng);
}

std::string world_path(const CompareOptions& options, const std::string& relative) {
  return options.source_dir + "/" + relative;
}

void run_table1(const CompareOptions& options, Planners& planners, CompareResults& results) {
  for (const CompareScenario& scenario : table1_scenarios()) {
    const auto start = Clock::now();
    std::vector<CompareWorld> worlds;
    for (const std::string& file : scenario.worlds) worlds.emplace_back(world_path(options, file));
    ScenarioResult out;
    out.scenario = &scenario;
    for (int trial = 0; trial < options.table1_trials; ++trial) {
      if (options.cancelled()) return;
      // Each trial its own pose (station, offset, yaw), walkers' time and noise seed.
      std::mt19937_64 rng(static_cast<uint64_t>(scenario.number) * 1'000'003u + static_cast<uint64_t>(trial));
      FramePose pose;
      pose.station_m = uniform(rng, scenario.station_from_m, scenario.station_to_m);
      pose.lateral_m = uniform(rng, -0.3, 0.3);
      pose.heading_rad = scenario.heading_rad + uniform(rng, -0.05, 0.05);
      pose.time_s = uniform(rng, 0.0, 20.0);
      pose.seed = static_cast<unsigned>(scenario.number * 1000 + trial + 1);
      const CompareWorld& world = worlds[static_cast<std::size_t>(trial) % worlds.size()];
      const SimFrame frame = world.scan(pose);
      const bool first = trial == 0;
      out.frames.push_back(
          plan_frame(planners, world, frame, pose, false, first ? &out.plot : nullptr));
      if (first) {
        const bool back = std::cos(scenario.heading_rad) < 0.0;
        const double from = back ? pose.station_m - 55.0 : pose.station_m - 5.0;
        out.plot.outline = world.outline(std::max(0.0, from), std::min(world.end_station_m(), from + 60.0),
                                         1.0, pose.time_s);
      }
    }
    if (options.progress != nullptr) {
      *options.progress << "bench compare: scenario " << scenario.number << " (" << scenario.name << "), "
                        << out.frames.size() << " frames, "
                        << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
    }
    results.scenarios.push_back(std::move(out));
  }
}

void run_tunnel(const CompareOptions& options, Planners& planners, CompareResults& results) {
  const CompareWorld world(world_path(options, kTunnelWorld));
  TunnelResult& tunnel = results.tunnel;
  tunnel.trials = options.tunnel_trials;
  tunnel.from_m = options.tunnel_from_m;
  tunnel.to_m = std::min(options.tunnel_to_m, world.end_station_m());
  tunnel.spacing_m = options.tunnel_spacing_m;
  for (int trial = 0; trial < options.tunnel_trials; ++trial) {
    const auto start = Clock::now();
    std::mt19937_64 rng(0x7ab1e3u + static_cast<uint64_t>(trial));
    // Trials start staggered within one spacing, so they plan different frames.
    const double offset = options.tunnel_spacing_m * trial / std::max(1, options.tunnel_trials);
    int frames = 0;
    for (double s = tunnel.from_m + offset; s <= tunnel.to_m; s += options.tunnel_spacing_m) {
      if (options.cancelled()) return;
      FramePose pose;
      pose.station_m = s;
      pose.lateral_m = uniform(rng, -0.2, 0.2);
      pose.heading_rad = uniform(rng, -0.03, 0.03);
      pose.time_s = s - tunnel.from_m;  // driving at 1 m/s: where the walker is
      pose.seed = static_cast<unsigned>(100000 + trial * 10000 + frames);
      const SimFrame frame = world.scan(pose);
      const bool probe = results.peak_rss_available && trial == 0 && frames < kMemoryProbeFrames;
      tunnel.frames.push_back(plan_frame(planners, world, frame, pose, probe, nullptr));
      if (probe) ++tunnel.memory_probe_frames;
      tunnel.trial_of_frame.push_back(trial);
      ++frames;
    }
    if (options.progress != nullptr) {
      *options.progress << "bench compare: tunnel trial " << trial + 1 << ", " << frames << " frames, "
                        << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
    }
  }
}

}  // namespace

CompareResults run_compare(const CompareOptions& options) {
  CompareResults results;
  results.options = options;
  results.started_utc = utc_now();
  results.machine = machine_text();
  results.load_average = read_first_line("/proc/loadavg");
  results.peak_rss_available = reset_peak_rss();
  const auto start = Clock::now();
  Planners planners(options.rrt_budget_s);
  run_table1(options, planners, results);
  if (!options.cancelled()) run_tunnel(options, planners, results);
  results.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  results.complete = !options.cancelled();
  return results;
}

}  // namespace flisp::bench

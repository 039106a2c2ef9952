// `flisp bench compare`: the FLISP UGV planner, grid A* (Method III) and
// Informed RRT* (Method II) on the same simulated OS1-64 frames, in one
// process, one after the other on one thread; the UAV planner on FLISP's path.
// Table I: the paper's nine scenarios; Table III: frames every few metres
// along the 1.2 km tunnel's true path (open loop, see docs/benchmarks.md).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tests/bench/compare_scenarios.h"
#include "tests/bench/compare_world.h"

namespace flisp::bench {

struct CompareOptions {
  bool quick = false;
  int table1_trials = 100;       ///< frames per scenario (quick: 3)
  int tunnel_trials = 5;         ///< drives along the tunnel (quick: 1)
  double tunnel_spacing_m = 10;  ///< between planned frames (quick: 25)
  /// Station 10, the missions' start in field_site.yaml's notes (at its ugv_start, 3 m in
  /// from the open portal, both baselines block: the vehicle within 0.7 m of unseen cells).
  double tunnel_from_m = 10;
  double tunnel_to_m = 1185;     ///< short of the terminal gate's face (quick: 150)
  double rrt_budget_s = 8.0;     ///< Informed RRT*'s max planning time (Table III: 8 s)
  std::string source_dir = ".";  ///< where config/worlds/ is
  std::function<bool()> cancelled = [] { return false; };
  std::ostream* progress = nullptr;  ///< a line per scenario and tunnel trial
};

/// One planner on one frame.
struct PlannerSample {
  std::string status;  ///< ok, degraded, stopped, invalid_input
  std::string reason;
  double time_ms = 0.0;  ///< wall clock around the call
  double cpu_ms = 0.0;   ///< this thread's CPU time in the call
  std::map<std::string, double> stages_ms;
  std::size_t waypoints = 0;
  double length_m = 0.0, smoothness_rad = 0.0, tortuosity = 0.0;
  PathTruth truth;
  /// Only on the tunnel's memory-probe frames (0 elsewhere): VmHWM in a repeat of
  /// the call, untimed, after malloc_trim and with VmHWM reset to the RSS before it
  /// (/proc/self/clear_refs), and how far it rose above that RSS: the call's own
  /// peak memory.
  double peak_rss_mib = 0.0, rss_rise_mib = 0.0;
  bool usable() const { return status == "ok" || status == "degraded"; }
  /// A path whose every point keeps the UGV's half width from everything.
  bool success() const { return usable() && truth.min_clearance_m >= kUgvHalfWidthM; }
};

struct UavSample {
  std::string status;
  double time_ms = 0.0;
  std::size_t waypoints = 0;
  double length_m = 0.0;
};

struct FrameResult {
  std::string world;
  FramePose pose;
  std::array<PlannerSample, kPlannerCount> planners;
  UavSample uav;
};

/// Trial 0 of a scenario, kept for its plot (world frame, plan view).
struct PlotTrial {
  CompareWorld::Outline outline;
  Eigen::Vector2d vehicle = Eigen::Vector2d::Zero();
  std::array<std::vector<Eigen::Vector2d>, kPlannerCount> paths;
  std::vector<Eigen::Vector2d> uav_path;
};

struct ScenarioResult {
  const CompareScenario* scenario = nullptr;
  std::vector<FrameResult> frames;
  PlotTrial plot;
};

struct TunnelResult {
  int trials = 0;
  double from_m = 0.0, to_m = 0.0, spacing_m = 0.0;
  std::vector<FrameResult> frames;
  std::vector<int> trial_of_frame;
  int memory_probe_frames = 0;  ///< the first frames of trial 1, planned again for their memory
};

struct CompareResults {
  CompareOptions options;
  std::string started_utc, machine, load_average;
  double elapsed_s = 0.0;
  bool peak_rss_available = false;  ///< /proc/self/clear_refs could be written
  std::vector<ScenarioResult> scenarios;
  TunnelResult tunnel;
  bool complete = false;  ///< false when cancelled
};

/// Runs both tables; throws std::runtime_error on a world file that cannot be read.
CompareResults run_compare(const CompareOptions& options);

}  // namespace flisp::bench

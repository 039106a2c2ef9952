// The paper's nine simulated scenarios (Table I) mapped onto our world files,
// the 1.2 km tunnel of Table III, and the paper's published figures to print
// beside ours. The mapping is documented in docs/benchmarks.md.
#pragma once

#include <string>
#include <vector>

namespace flisp::bench {

/// Table I of the paper: averages over 100 simulated trials.
struct PaperTable1 {
  double ugv_ms, uav_ms, ugv_waypoints, uav_waypoints, ugv_length_m, uav_length_m;
};

struct CompareScenario {
  int number;        ///< the paper's scenario number (1-9)
  std::string name;  ///< the paper's wording
  /// World files (relative to the source tree); trials take them in turn
  /// (scenario 2, "normal curved segment", alternates a left and a right turn).
  std::vector<std::string> worlds;
  /// Trials stand at a station drawn uniformly from this range (the part of the
  /// world where the scenario's feature is within the planners' horizons).
  double station_from_m, station_to_m;
  double heading_rad;  ///< 0 forwards, pi facing back (scenario 9)
  PaperTable1 paper;
};

const std::vector<CompareScenario>& table1_scenarios();

/// Table III of the paper, one method (mean over 5 trials on the 1.2 km tunnel).
struct PaperTable3 {
  double success_percent, smoothness_rad, tortuosity, latency_ms, latency_std_ms, cpu_percent,
      cpu_std_percent, ram_mb;
};

enum PlannerIndex { kFlisp = 0, kAstar = 1, kRrtStar = 2, kPlannerCount = 3 };
/// "flisp", "astar", "rrt_star" (JSON keys) and the report's labels.
const char* planner_key(int planner);
const char* planner_label(int planner);
const PaperTable3& paper_table3(int planner);

/// The 1.2 km tunnel of Table III.
constexpr const char* kTunnelWorld = "config/worlds/field_site.yaml";

/// The goals (reported with PASS/MISS, not enforced).
constexpr double kGoalSpeedupAstar = 50.0;
constexpr double kGoalSpeedupRrt = 10000.0;
constexpr double kGoalSmoothnessRad = 0.016;
constexpr double kGoalTortuosity = 1.03;
constexpr double kGoalSuccessPercent = 100.0;

}  // namespace flisp::bench

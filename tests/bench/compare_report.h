// `flisp bench compare`'s report: Markdown (the paper's Tables I and III with
// the paper's figures beside ours, the speed-ups, the lateral error and
// clearance the paper does not report, the goals) and the same as JSON.
#pragma once

#include <string>

#include "tests/bench/compare_stats.h"

namespace flisp::bench {

/// `command`: how the run was started, printed so the report can be remade.
std::string markdown_report(const CompareResults& results, const CompareSummary& summary,
                            const std::string& command);
/// Keys: "command", "started_utc", "machine", "quick", "localization",
/// "planners" (["flisp", "astar", "rrt_star"]), "table1" {"trials_per_scenario",
/// "scenarios": [{"number", "name", "worlds", "paper", "planners" {key: summary},
/// "uav", "speedup_vs_astar", "speedup_vs_rrt_star"}], "all"}, "table3" {...,
/// "planners" {key: summary}, "paper" {key: ...}}, "ratios", "goals".
std::string json_report(const CompareResults& results, const CompareSummary& summary,
                        const std::string& command);

}  // namespace flisp::bench

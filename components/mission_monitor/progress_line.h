// The monitor's one-line progress display:
//
//   [########............]  48.2/105.0 m  46%  sim 52.1 s  wall 17.3 s  pace 3.01x
//   ugv 41 ms  uav 9 ms  sep 2.4 m  | uav hold: path stale (1.2 s old)
//
// (one line in reality). Latencies are the medians over the cycles since the
// previous line; warnings name a planner whose last status was not OK, a
// follower holding, the UAV outside the communication sphere, and collisions.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "components/mission_monitor/mission_end.h"
#include "components/mission_monitor/mission_record.h"

namespace flisp::mission {

struct ProgressView {
  double covered_m = 0.0;  ///< NaN before the first progress report
  double total_m = 0.0;    ///< from the start station to the end station
  double sim_s = 0.0;
  double wall_s = 0.0;
  double ugv_latency_s = 0.0;  ///< NaN: no cycle since the last line
  double uav_latency_s = 0.0;
  double separation_m = 0.0;  ///< NaN: a pose still missing
  std::vector<std::string> warnings;
};

/// The view of `record` now; takes the planners' latency windows (see
/// PlannerCycles::take_window_median_s). `end`: where the mission ends and which
/// way the UGV travels.
ProgressView progress_view(MissionRecord& record, const MissionEnd& end, double sim_s,
                           double wall_s);

/// The line, without a newline; cut to `width` characters when width > 0.
std::string progress_line(const ProgressView& view, std::size_t width);

}  // namespace flisp::mission

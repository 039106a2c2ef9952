// The paper's smoothness S and tortuosity τ (section VI-A) of every path a
// planner published, each path as it was planned (its own frame: both
// measures do not change under a rigid motion), summarised over the mission.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "components/mission_monitor/sample_stats.h"

namespace flisp::mission {

class PlannedPaths {
 public:
  void add(const std::vector<Eigen::Vector3d>& path);

  std::size_t paths() const { return paths_; }
  /// Paths with fewer than two points (a stop: BLOCKED, INVALID): no S or τ.
  std::size_t empty_paths() const { return empty_paths_; }
  const RunningStats& smoothness_rad() const { return smoothness_rad_; }
  /// Over the paths whose ends differ (τ is undefined otherwise).
  const RunningStats& tortuosity() const { return tortuosity_; }

 private:
  std::size_t paths_ = 0;
  std::size_t empty_paths_ = 0;
  RunningStats smoothness_rad_;
  RunningStats tortuosity_;
};

}  // namespace flisp::mission

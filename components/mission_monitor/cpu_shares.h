// Each component's share of a CPU core over the mission, from the framework's
// health reports (ComponentHealth.cpu_fraction: executor thread CPU time per
// wall second, 1.0 = one core, about once a second per component).
#pragma once

#include <map>
#include <string>

#include "components/mission_monitor/sample_stats.h"

namespace flisp::mission {

class CpuShares {
 public:
  /// One report of `component` in `process`.
  void add(const std::string& process, const std::string& component, double cpu_fraction);

  /// Keyed "process/component", in name order.
  const std::map<std::string, RunningStats>& components() const { return shares_; }
  /// Sum of the components' mean shares: the cores the deployment kept busy.
  double total_mean() const;

 private:
  std::map<std::string, RunningStats> shares_;
};

}  // namespace flisp::mission

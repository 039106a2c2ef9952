#include "components/mission_monitor/cpu_shares.h"

namespace flisp::mission {

void CpuShares::add(const std::string& process, const std::string& component,
                    double cpu_fraction) {
  shares_[process + "/" + component].add(cpu_fraction);
}

double CpuShares::total_mean() const {
  double total = 0.0;
  for (const auto& [name, stats] : shares_) total += stats.mean();
  return total;
}

}  // namespace flisp::mission

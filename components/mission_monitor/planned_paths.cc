#include "components/mission_monitor/planned_paths.h"

#include <cmath>

#include "components/path_metrics/path_metrics.h"

namespace flisp::mission {

void PlannedPaths::add(const std::vector<Eigen::Vector3d>& path) {
  ++paths_;
  if (path.size() < 2) {
    ++empty_paths_;
    return;
  }
  smoothness_rad_.add(metrics::path_smoothness(path));
  const double tortuosity = metrics::path_tortuosity(path);
  if (std::isfinite(tortuosity)) tortuosity_.add(tortuosity);
}

}  // namespace flisp::mission

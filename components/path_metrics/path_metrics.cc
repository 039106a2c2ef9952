#include "components/path_metrics/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::metrics {

double path_smoothness(const std::vector<Eigen::Vector3d>& path) {
  double total = 0.0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  bool have_previous = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d segment = path[i + 1] - path[i];
    const double length = segment.norm();
    if (length <= 1e-12) continue;
    const Eigen::Vector3d direction = segment / length;
    // Clamped: rounding can push the dot product of parallel unit vectors past 1.
    if (have_previous) total += std::acos(std::clamp(previous.dot(direction), -1.0, 1.0));
    previous = direction;
    have_previous = true;
  }
  return total;
}

double path_length(const std::vector<Eigen::Vector3d>& path) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) total += (path[i + 1] - path[i]).norm();
  return total;
}

double path_tortuosity(const std::vector<Eigen::Vector3d>& path) {
  if (path.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const double horizon = (path.back() - path.front()).norm();
  if (horizon <= 1e-12) return std::numeric_limits<double>::quiet_NaN();
  return path_length(path) / horizon;
}

}  // namespace flisp::metrics

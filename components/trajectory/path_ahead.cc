#include "components/trajectory/path_ahead.h"

#include <algorithm>

namespace flisp::trajectory {
namespace {
constexpr double kReachedM = 0.01;  // closer than this, the end is reached
}  // namespace

std::vector<Eigen::Vector3d> path_ahead(const std::vector<Eigen::Vector3d>& path,
                                        const Eigen::Vector3d& from, double min_gap_m) {
  if (path.empty()) return {};
  // The polyline segment nearest to `from`; waypoints after it are ahead.
  std::size_t next = 0;
  double best = (path.front() - from).squaredNorm();
  bool beyond_end = false;  // the nearest point is the path's end, reached or passed
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d ab = path[i + 1] - path[i];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((from - path[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (path[i] + u * ab - from).squaredNorm();
    if (d2 < best) {
      best = d2;
      next = i + 1;
      beyond_end = next + 1 == path.size() && u >= 1.0;
    }
  }
  if (beyond_end) return {};
  std::vector<Eigen::Vector3d> ahead;
  for (std::size_t i = next; i < path.size(); ++i) {
    if ((path[i] - from).norm() >= min_gap_m) ahead.push_back(path[i]);
  }
  // The end of the path is kept however close: the vehicle must reach it.
  if (ahead.empty() && (path.back() - from).norm() > kReachedM) ahead.push_back(path.back());
  return ahead;
}

}  // namespace flisp::trajectory

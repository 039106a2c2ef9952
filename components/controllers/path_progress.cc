#include "components/controllers/path_progress.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flisp::control {
namespace {
constexpr double kSameVertexM = 1e-6;  // horizontally closer than this: one vertex
}  // namespace

PathProgress::PathProgress(const std::vector<Eigen::Vector3d>& path) {
  for (const Eigen::Vector3d& p : path) {
    const Eigen::Vector2d xy = p.head<2>();
    if (!vertices_.empty() && (xy - vertices_.back()).norm() < kSameVertexM) continue;
    arc_.push_back(vertices_.empty() ? 0.0 : arc_.back() + (xy - vertices_.back()).norm());
    vertices_.push_back(xy);
  }
}

double PathProgress::arc_length_of(const Eigen::Vector3d& point) const {
  if (!usable()) return 0.0;
  const Eigen::Vector2d xy = point.head<2>();
  const std::size_t last = vertices_.size() - 2;  // index of the last segment
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  for (std::size_t i = 0; i <= last; ++i) {
    const Eigen::Vector2d ab = vertices_[i + 1] - vertices_[i];
    const double length = arc_[i + 1] - arc_[i];
    double u = (xy - vertices_[i]).dot(ab) / (length * length);
    // Inner ends are clamped; the path's own ends extend along their segment.
    if (i > 0) u = std::max(u, 0.0);
    if (i < last) u = std::min(u, 1.0);
    const double d2 = (vertices_[i] + u * ab - xy).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = arc_[i] + u * length;
    }
  }
  return best_s;
}

double PathProgress::heading_at(double arc_m) const {
  if (!usable()) return 0.0;
  // The segment whose end is the first vertex beyond arc_m, within the path.
  const auto beyond = std::upper_bound(arc_.begin() + 1, arc_.end() - 1, arc_m);
  const std::size_t end = static_cast<std::size_t>(beyond - arc_.begin());
  const Eigen::Vector2d d = vertices_[end] - vertices_[end - 1];
  return std::atan2(d.y(), d.x());
}

}  // namespace flisp::control

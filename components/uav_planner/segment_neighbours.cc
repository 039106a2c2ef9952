#include "components/uav_planner/segment_neighbours.h"

#include <algorithm>
#include <cmath>

namespace flisp::uav {

void SegmentNeighbours::build(const ReferencePaths& reference,
                              const std::vector<Eigen::Vector3d>& waypoints,
                              const std::vector<CorridorPoint>& corridor_points,
                              double comm_radius_m, double corridor_radius_m) {
  const std::size_t segments = waypoints.size() > 1 ? waypoints.size() - 1 : 0;
  struct Reach {
    Eigen::Vector3f centre;
    float radius_sq, u_lo, u_hi;
  };
  std::vector<Reach> reach(segments);
  double longest = 0.0;
  for (std::size_t j = 0; j < segments; ++j) {
    const Eigen::Vector3d& l0 = reference.points[j].lowest;
    const Eigen::Vector3d& l1 = reference.points[j + 1].lowest;
    const double length = (l1 - l0).norm();
    longest = std::max(longest, length);
    const double radius = 0.5 * length + comm_radius_m + corridor_radius_m;
    const double u0 = waypoints[j].dot(reference.up), u1 = waypoints[j + 1].dot(reference.up);
    reach[j] = {(0.5 * (l0 + l1)).cast<float>(), static_cast<float>(radius * radius),
                static_cast<float>(std::min(u0, u1) - corridor_radius_m),
                static_cast<float>(std::max(u0, u1) + corridor_radius_m)};
  }
  // A point near segment s (the path grid's, nearest its cell) can be within the
  // reach of segment j only if their stations differ by less than the reach plus
  // a segment: at most `span` segments apart (the tunnel never folds back on
  // itself within a few metres).
  const double spacing = reference.points.size() > 1
                             ? std::max(1e-3, reference.points[1].station_m - reference.points[0].station_m)
                             : 1.0;
  const auto span = static_cast<std::int32_t>(
                        std::ceil((comm_radius_m + corridor_radius_m + longest) / spacing)) + 1;
  pairs_.clear();
  const Eigen::Vector3f up = reference.up.cast<float>();
  for (const CorridorPoint& c : corridor_points) {
    const float u = c.point.dot(up);
    const std::int32_t first = std::max<std::int32_t>(0, c.segment - span);
    const std::int32_t last = std::min<std::int32_t>(static_cast<std::int32_t>(segments) - 1, c.segment + span);
    for (std::int32_t j = first; j <= last; ++j) {
      const Reach& r = reach[static_cast<std::size_t>(j)];
      if (u >= r.u_lo && u <= r.u_hi && (c.point - r.centre).squaredNorm() <= r.radius_sq) {
        pairs_.emplace_back(j, c.point);
      }
    }
  }
  // Counting sort by segment into contiguous runs.
  offsets_.assign(segments + 1, 0);
  for (const auto& [j, p] : pairs_) ++offsets_[static_cast<std::size_t>(j) + 1];
  for (std::size_t j = 0; j < segments; ++j) offsets_[j + 1] += offsets_[j];
  points_.resize(pairs_.size());
  std::vector<std::size_t> next(offsets_.begin(), offsets_.end() - 1);
  for (const auto& [j, p] : pairs_) points_[next[static_cast<std::size_t>(j)]++] = p;
}

double SegmentNeighbours::nearest_distance(std::size_t segment, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b) const {
  // Squared distances in float, one square root at the end.
  const Eigen::Vector3f af = a.cast<float>();
  const Eigen::Vector3f ab = (b - a).cast<float>();
  const float length_sq = ab.squaredNorm();
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t k = offsets_[segment]; k < offsets_[segment + 1]; ++k) {
    const Eigen::Vector3f ae = points_[k] - af;
    const float t = length_sq > 0.0f ? std::clamp(ae.dot(ab) / length_sq, 0.0f, 1.0f) : 0.0f;
    best = std::min(best, (ae - t * ab).squaredNorm());
  }
  return std::sqrt(static_cast<double>(best));
}

}  // namespace flisp::uav

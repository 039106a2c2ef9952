#include "components/uav_planner/segment_neighbours.h"

#include <algorithm>
#include <cmath>

namespace flisp::uav {

void SegmentNeighbours::build(const ReferencePaths& reference,
                              const std::vector<Eigen::Vector3d>& waypoints,
                              const std::vector<CorridorPoint>& corridor_points,
                              double comm_radius_m, double corridor_radius_m) {
  const std::size_t segments = waypoints.size() > 1 ? waypoints.size() - 1 : 0;
  reach_.resize(segments);
  std::vector<Reach>& reach = reach_;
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
  xs_.resize(pairs_.size());
  ys_.resize(pairs_.size());
  zs_.resize(pairs_.size());
  next_.assign(offsets_.begin(), offsets_.end() - 1);
  for (const auto& [j, p] : pairs_) {
    const std::size_t k = next_[static_cast<std::size_t>(j)]++;
    xs_[k] = p.x();
    ys_[k] = p.y();
    zs_[k] = p.z();
  }
  build_chunks();
}

void SegmentNeighbours::build_chunks() {
  const std::size_t segments = this->segments();
  chunks_.assign(segments + 1, 0);
  lo_.clear();
  hi_.clear();
  for (std::size_t j = 0; j < segments; ++j) {
    for (std::size_t first = offsets_[j]; first < offsets_[j + 1]; first += kChunk) {
      const std::size_t last = std::min(first + kChunk, offsets_[j + 1]);
      Eigen::Vector3f lo(xs_[first], ys_[first], zs_[first]), hi = lo;
      for (std::size_t k = first + 1; k < last; ++k) {
        const Eigen::Vector3f p(xs_[k], ys_[k], zs_[k]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      lo_.push_back(lo);
      hi_.push_back(hi);
    }
    chunks_[j + 1] = lo_.size();
  }
}

double SegmentNeighbours::nearest_distance(std::size_t segment, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, double below_m) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (offsets_[segment] == offsets_[segment + 1]) return kNone;
  // The optimiser's inner loop (every candidate, both its segments). Squared
  // distances in float over the coordinate arrays, one square root at the end.
  const float ax = static_cast<float>(a.x()), ay = static_cast<float>(a.y()),
              az = static_cast<float>(a.z());
  const Eigen::Vector3f ab = (b - a).cast<float>();
  const float bx = ab.x(), by = ab.y(), bz = ab.z();
  const float length_sq = ab.squaredNorm();
  // The sums grouped as Eigen's 3-vector dot() and squaredNorm() group them, so
  // that the distances are bit for bit those of the Vector3f version.
  const auto distance_sq = [&](std::size_t k) {
    const float ex = xs_[k] - ax, ey = ys_[k] - ay, ez = zs_[k] - az;
    float t = length_sq > 0.0f ? (ex * bx + (ey * by + ez * bz)) / length_sq : 0.0f;
    t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    const float dx = ex - t * bx, dy = ey - t * by, dz = ez - t * bz;
    return dx * dx + (dy * dy + dz * dz);
  };
  // A point nearer than `below_m` has a squared distance below `limit` even in
  // float (the factor is many float roundings); one not found is farther than
  // below_m.
  float best = below_m < kNone ? static_cast<float>(below_m * below_m * (1.0 + 1e-6))
                               : std::numeric_limits<float>::infinity();
  const float limit = best;
  // The segment's box; a chunk whose box is farther from it than the best so far
  // (with a margin for the float rounding of the distances) holds no nearer point.
  const Eigen::Vector3f a_f(ax, ay, az), b_f = a_f + ab;
  const Eigen::Vector3f seg_lo = a_f.cwiseMin(b_f), seg_hi = a_f.cwiseMax(b_f);
  for (std::size_t c = chunks_[segment]; c < chunks_[segment + 1]; ++c) {
    const Eigen::Vector3f gap =
        (lo_[c] - seg_hi).cwiseMax(seg_lo - hi_[c]).cwiseMax(Eigen::Vector3f::Zero());
    if (gap.squaredNorm() > best * 1.001f + 1e-3f) continue;
    const std::size_t first = offsets_[segment] + kChunk * (c - chunks_[segment]);
    const std::size_t last = std::min(first + kChunk, offsets_[segment + 1]);
    for (std::size_t k = first; k < last; ++k) best = std::min(best, distance_sq(k));
  }
  if (!(best < limit)) return kNone;
  return std::sqrt(static_cast<double>(best));
}

}  // namespace flisp::uav

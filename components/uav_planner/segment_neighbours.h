// The obstacle search of eq. (28): for each UAV path segment, the corridor points
// that any position the optimiser may give that segment can come within the
// corridor radius of. As in the prototype, a radius search around each segment's
// midpoint (radius L/2 + comm sphere + corridor), then an exact point-to-segment
// distance (eq. (29)) per query; the points are copied per segment, contiguous,
// in chunks of up to kChunk (cloud order: neighbours in the scan, so close
// together) with a bounding box each, so that a query skips the chunks that
// cannot hold a nearer point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/reference_paths.h"

namespace flisp::uav {

class SegmentNeighbours {
 public:
  /// Segment j joins waypoints j and j+1. A waypoint may move anywhere within
  /// `comm_radius_m` of its P_lowest point but keeps its height along up, so a
  /// point is kept for segment j when it lies within |P_l(j+1) - P_l(j)| / 2 +
  /// comm_radius_m + corridor_radius_m of the midpoint of P_l(j), P_l(j+1) and
  /// within corridor_radius_m (along up) of the heights of waypoints j, j+1. Only
  /// the segments within that reach of a point's own segment (by station) are
  /// tested, so the cost grows with the points, not points x segments.
  void build(const ReferencePaths& reference, const std::vector<Eigen::Vector3d>& waypoints,
             const std::vector<CorridorPoint>& corridor_points, double comm_radius_m,
             double corridor_radius_m);

  std::size_t segments() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// Points kept for segment j, all segments together (a point near two segments counts twice).
  std::size_t size(std::size_t segment) const { return offsets_[segment + 1] - offsets_[segment]; }
  std::size_t total() const { return xs_.size(); }

  /// Eq. (28)-(29): the distance from the segment a-b to the nearest point kept for
  /// `segment`; +infinity when none was kept. With `below_m` (the optimiser's
  /// costs ignore points beyond the corridor radius), the search may stop at that
  /// distance: the same distance when the nearest point is nearer than below_m,
  /// +infinity when it is farther (at below_m itself, within float rounding,
  /// either).
  double nearest_distance(std::size_t segment, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          double below_m = std::numeric_limits<double>::infinity()) const;

  static constexpr std::size_t kChunk = 8;

 private:
  void build_chunks();

  std::vector<std::size_t> offsets_;
  // The kept points, segment by segment, as coordinate arrays (the distance loop
  // reads each coordinate contiguously).
  std::vector<float> xs_, ys_, zs_;
  // Chunk k of segment j holds points offsets_[j] + kChunk (k - chunks_[j]) on;
  // its box is lo_[k], hi_[k].
  std::vector<std::size_t> chunks_;
  std::vector<Eigen::Vector3f> lo_, hi_;
  // Build only, kept so that a long-lived planner does not reallocate them.
  struct Reach {
    Eigen::Vector3f centre;
    float radius_sq, u_lo, u_hi;
  };
  std::vector<Reach> reach_;
  std::vector<std::pair<std::int32_t, Eigen::Vector3f>> pairs_;
  std::vector<std::size_t> next_;
};

}  // namespace flisp::uav

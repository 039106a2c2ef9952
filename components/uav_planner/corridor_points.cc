#include "components/uav_planner/corridor_points.h"

#include <algorithm>
#include <cmath>

namespace flisp::uav {

std::size_t gather_corridor_points(const ugv::CloudView& cloud, const PathGrid& grid,
                                   const Eigen::Vector3d& up, const CorridorReach& reach,
                                   std::vector<CorridorPoint>& out) {
  out.clear();
  std::size_t non_finite = 0;
  const Eigen::Vector3f upf = up.cast<float>();
  const Eigen::Vector3f e1 = grid.e1().cast<float>();
  const Eigen::Vector3f e2 = grid.e2().cast<float>();
  const float band_lo = static_cast<float>(reach.uav_u_min);
  const float band_hi = static_cast<float>(reach.uav_u_max);
  const float radius = static_cast<float>(reach.corridor_radius_m);
  const float lateral = static_cast<float>(reach.lateral_reach_m);
  const float lo = band_lo - radius, hi = band_hi + radius;
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) {
    const float u = p.dot(upf);
    // A non-finite coordinate makes u non-finite (inf or NaN), which fails the band.
    if (!(u >= lo && u <= hi)) {
      if (!std::isfinite(u)) ++non_finite;
      return;
    }
    const float a = p.dot(e1), b = p.dot(e2);
    const int segment = grid.segment_at(a, b);
    if (segment < 0) return;
    const float dz = u < band_lo ? band_lo - u : (u > band_hi ? u - band_hi : 0.0f);
    const float beside = std::sqrt(std::max(0.0f, radius * radius - dz * dz));
    if (grid.horizontal_distance(segment, a, b) <= lateral + beside) out.push_back({p, segment});
  });
  return non_finite;
}

}  // namespace flisp::uav

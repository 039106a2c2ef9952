#include "components/sim_ugv/centreline_ahead.h"

#include <algorithm>
#include <cmath>

namespace flisp::sim {

std::vector<CentrelinePoint> centreline_ahead(const WorldQueries& world, double station_m,
                                              bool forward, double ahead_m, double spacing_m) {
  const double end = world.world().end_station_m();
  const double start = std::clamp(station_m, 0.0, end);
  const double stop = std::clamp(forward ? start + ahead_m : start - ahead_m, 0.0, end);
  const double direction = forward ? 1.0 : -1.0;
  // The floor's rise per metre of travel, the same everywhere (World::slope).
  const double pitch = -std::atan(direction * world.world().slope);
  std::vector<CentrelinePoint> points;
  const int count = static_cast<int>(std::floor(std::abs(stop - start) / spacing_m + 1e-9));
  for (int i = 0; i <= count; ++i) {
    const double s = start + direction * spacing_m * i;
    const Eigen::Vector3d tangent = world.centreline_tangent(s) * direction;
    points.push_back({s, world.centreline_point(s), std::atan2(tangent.y(), tangent.x()), pitch});
  }
  if (std::abs(points.back().station_m - stop) > 1e-6) {  // end exactly at the clip
    const Eigen::Vector3d tangent = world.centreline_tangent(stop) * direction;
    points.push_back(
        {stop, world.centreline_point(stop), std::atan2(tangent.y(), tangent.x()), pitch});
  }
  return points;
}

}  // namespace flisp::sim

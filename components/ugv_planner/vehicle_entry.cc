#include "components/ugv_planner/vehicle_entry.h"

#include <cmath>

namespace flisp::ugv {

namespace {
// A start this close to the vehicle is left where it is.
constexpr double kMinOffsetM = 0.01;
}  // namespace

VehicleEntry start_at_vehicle(const std::vector<Eigen::Vector3d>& path, double vehicle_y_m,
                              double shrink, double max_heading_rad,
                              const FloorCrossSection& floor) {
  VehicleEntry entry;
  entry.path_m = path;
  if (path.empty()) return entry;
  entry.offset_m = shrink * (vehicle_y_m - path.front().y());
  if (!(std::abs(entry.offset_m) >= kMinOffsetM)) {
    entry.offset_m = 0.0;
    return entry;
  }
  // The smooth step's steepest slope is 1.5 o / E (at t = 1/2).
  const double entry_m = 1.5 * std::abs(entry.offset_m) / std::tan(max_heading_rad);
  double s = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) s += (path[i] - path[i - 1]).head<2>().norm();
    if (!(s < entry_m)) break;
    const double t = s / entry_m;
    const double o = entry.offset_m * (1.0 - t * t * (3.0 - 2.0 * t));
    entry.path_m[i].y() += o;
    entry.path_m[i].z() += floor.rise_from_path_m(o);
    entry.moved_points = i + 1;
  }
  return entry;
}

}  // namespace flisp::ugv

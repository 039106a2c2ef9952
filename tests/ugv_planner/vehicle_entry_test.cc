// The path's start moved onto an off-centre vehicle (vehicle_entry.h).
#include "components/ugv_planner/vehicle_entry.h"

#include <cmath>

#include <catch2/catch.hpp>

namespace flisp::ugv {
namespace {

std::vector<Eigen::Vector3d> axis_path(double floor_z) {
  std::vector<Eigen::Vector3d> path;
  for (double x = 0.0; x <= 48.0; x += 3.0) path.emplace_back(x, 1.3, floor_z);
  return path;
}

TEST_CASE("the start moves onto the vehicle and fades smoothly into the path", "[entry]") {
  // The vehicle 1.3 m right of the axis (the path on the axis at y = 1.3 in the
  // aligned frame), on a clean 13 m circular floor.
  const FloorCrossSection floor{6.5, 6.5, 0.0};
  const auto path = axis_path(-1.2);
  const VehicleEntry entry = start_at_vehicle(path, 0.0, 1.0, 0.2, floor);
  CHECK(entry.offset_m == Approx(-1.3));
  REQUIRE(entry.path_m.size() == path.size());
  CHECK(entry.path_m.front().y() == Approx(0.0));
  // On the floor beside the axis: the invert rises R - sqrt(R^2 - 1.3^2) there.
  CHECK(entry.path_m.front().z() == Approx(-1.2 + 6.5 - std::sqrt(6.5 * 6.5 - 1.3 * 1.3)));
  // Entry length 1.5 * 1.3 / tan(0.2) = 9.6 m: points at 0, 3, 6, 9 m are moved.
  CHECK(entry.moved_points == 4);
  for (std::size_t i = entry.moved_points; i < path.size(); ++i) CHECK(entry.path_m[i] == path[i]);
  // Monotone, and no steeper than the limit between points (a smooth step's chord).
  for (std::size_t i = 1; i < entry.path_m.size(); ++i) {
    const Eigen::Vector3d d = entry.path_m[i] - entry.path_m[i - 1];
    CHECK(d.y() >= 0.0);
    CHECK(d.y() / d.x() <= std::tan(0.2) * 1.0001);
  }
}

TEST_CASE("no offset, no shrink: the path as it was", "[entry]") {
  const FloorCrossSection floor{6.5, 6.5, 0.0};
  const auto path = axis_path(-1.2);
  const VehicleEntry on_it = start_at_vehicle(path, 1.3, 1.0, 0.2, floor);
  CHECK(on_it.moved_points == 0);
  CHECK(on_it.path_m == path);
  const VehicleEntry off = start_at_vehicle(path, 0.0, 0.0, 0.2, floor);
  CHECK(off.moved_points == 0);
  CHECK(off.path_m == path);
  CHECK(start_at_vehicle({}, 0.0, 1.0, 0.2, floor).path_m.empty());
}

}  // namespace
}  // namespace flisp::ugv

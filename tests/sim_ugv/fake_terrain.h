// Floors with analytic answers for the vehicle models' tests: a height
// function of the plan position, an optional wall across x, and water on an
// x range.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "components/sim_ugv/terrain.h"

namespace flisp::sim::test {

class FakeTerrain : public Terrain {
 public:
  std::function<double(double x, double y)> height = [](double, double) { return 0.0; };
  double wall_x_m = std::numeric_limits<double>::infinity();  ///< a wall facing -x
  double water_from_x_m = std::numeric_limits<double>::infinity();
  double water_to_x_m = std::numeric_limits<double>::infinity();
  double water_slip = 0.0;

  FloorContact floor_under(const Eigen::Vector3d& point) const override {
    FloorContact floor;
    const double x = point.x();
    const double y = point.y();
    const double h = 1e-4;
    floor.height_m = height(x, y);
    floor.normal = Eigen::Vector3d(-(height(x + h, y) - height(x - h, y)) / (2 * h),
                                   -(height(x, y + h) - height(x, y - h)) / (2 * h), 1.0)
                       .normalized();
    floor.water = x >= water_from_x_m && x <= water_to_x_m;
    floor.wheel_slip = floor.water ? water_slip : 0.0;
    return floor;
  }

  std::optional<Contact> sphere_contact(const Eigen::Vector3d& centre, double radius_m,
                                        double /*t_s*/) const override {
    const double penetration = centre.x() + radius_m - wall_x_m;
    if (penetration <= 0.0) return std::nullopt;
    return Contact{"wall", Eigen::Vector3d(wall_x_m, centre.y(), centre.z()), penetration};
  }
};

/// The invert of a circular tunnel of radius R along x: z = R - sqrt(R^2 - y^2).
inline std::function<double(double, double)> circular_invert(double radius_m) {
  return [radius_m](double, double y) { return radius_m - std::sqrt(radius_m * radius_m - y * y); };
}

}  // namespace flisp::sim::test

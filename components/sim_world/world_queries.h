// Geometric questions the vehicle models ask of a world: where a point is
// along the tunnel, the floor under it, and how far a body is from anything it
// could hit.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {


/// Station and lateral offset of a point's plan-view position.
struct TunnelCoordinates {
  double station_m = 0.0;
  double lateral_m = 0.0;
  double heading_rad = 0.0;  ///< direction of the centreline there, world frame
};

struct FloorContact {
  double height_m = 0.0;     ///< world z of the floor under the point
  Eigen::Vector3d normal;    ///< unit, world frame, pointing up
  bool water = false;        ///< on a water patch
  double wheel_slip = 0.0;   ///< the patch's slip, 0 when dry
};

/// The closest thing a sphere touches, if any.
struct Contact {
  std::string what;   ///< "wall", "floor", "gate <name>", "person <name>"
  Eigen::Vector3d point;   ///< world frame
  double penetration_m = 0.0;
};

class WorldQueries {
 public:
  explicit WorldQueries(World world);
  ~WorldQueries();
  WorldQueries(WorldQueries&&) noexcept;
  WorldQueries& operator=(WorldQueries&&) noexcept;

  const World& world() const;
  TunnelCoordinates locate(const Eigen::Vector3d& point) const;
  /// Point of the floor centreline at a station, and its unit plan-view tangent.
  Eigen::Vector3d centreline_point(double station_m) const;
  Eigen::Vector3d centreline_tangent(double station_m) const;
  /// Height of the tunnel axis (centre of the circular section) above the invert.
  double axis_height_m() const;
  /// World point at a station and lateral offset, `height_m` above the floor
  /// there (0: on the floor, where a vehicle or a person stands).
  Eigen::Vector3d point_at(double station_m, double lateral_m, double height_m) const;
  FloorContact floor_under(const Eigen::Vector3d& point) const;
  /// A sphere of `radius_m` at `centre` at time t: the deepest contact with the
  /// lining, floor, a gate or a person, or nothing when clear.
  std::optional<Contact> sphere_contact(const Eigen::Vector3d& centre, double radius_m,
                                        double t_s) const;
  /// Distance from a point to the nearest wall, floor, gate or person (>= 0, 0 inside).
  double clearance(const Eigen::Vector3d& point, double t_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::sim

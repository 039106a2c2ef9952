// What the vehicle models need of a world: the floor under a point and the
// deepest contact of a sphere. An interface (rather than WorldQueries itself)
// so the models are tested against floors with known analytic answers
// (tests/sim_ugv/fake_terrain.h); WorldTerrain adapts the real world.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "components/sim_world/world_queries.h"

namespace flisp::sim {

class Terrain {
 public:
  virtual ~Terrain() = default;
  /// The floor under the plan-view position of `point` (world frame).
  virtual FloorContact floor_under(const Eigen::Vector3d& point) const = 0;
  /// Deepest contact of a sphere at time t [s], or nothing when clear.
  virtual std::optional<Contact> sphere_contact(const Eigen::Vector3d& centre, double radius_m,
                                                double t_s) const = 0;
};

/// The real world's geometry as a Terrain; `queries` must outlive it.
class WorldTerrain : public Terrain {
 public:
  explicit WorldTerrain(const WorldQueries& queries) : queries_(queries) {}
  FloorContact floor_under(const Eigen::Vector3d& point) const override {
    return queries_.floor_under(point);
  }
  std::optional<Contact> sphere_contact(const Eigen::Vector3d& centre, double radius_m,
                                        double t_s) const override {
    return queries_.sphere_contact(centre, radius_m, t_s);
  }

 private:
  const WorldQueries& queries_;
};

}  // namespace flisp::sim

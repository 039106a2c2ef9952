// Ray casting against a world: the static triangle mesh through Intel Embree
// (kept out of this header), plus moving primitives (people as cylinders,
// vehicles as boxes) intersected analytically for each batch of rays.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_mesh.h"

namespace flisp::sim {

struct Ray {
  Eigen::Vector3f origin;     ///< world frame [m]
  Eigen::Vector3f direction;  ///< unit
};

struct RayHit {
  float distance_m = 0.0f;    ///< along the ray; +inf when nothing was hit
  Surface surface = Surface::kNone;
  /// Unit surface normal, world frame, on the side the ray came from (so that
  /// -normal.dot(direction) is the cosine of the incidence angle).
  Eigen::Vector3f normal{0.0f, 0.0f, 0.0f};
};

/// A box-shaped body (a vehicle) at a pose.
struct OrientedBox {
  Eigen::Vector3d centre;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< body to world
  Eigen::Vector3d half_extents{0.3, 0.3, 0.1};
};

/// The moving things of one instant.
struct DynamicScene {
  std::vector<Cylinder> people;
  std::vector<OrientedBox> vehicles;
};

class RayCaster {
 public:
  /// Builds the acceleration structure once (a 1.2 km tunnel: well under a second).
  /// `threads` > 1 splits each large cast() over that many threads (the
  /// calling one included); results do not depend on it.
  explicit RayCaster(const TriangleMesh& mesh, std::size_t threads = 1);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// Nearest hit of each ray between min_m and max_m, against the mesh and `scene`.
  /// Thread-safe for concurrent calls.
  void cast(const std::vector<Ray>& rays, float min_m, float max_m, const DynamicScene& scene,
            std::vector<RayHit>& hits) const;

 private:
  void cast_range(const std::vector<Ray>& rays, std::size_t begin, std::size_t end, float min_m,
                  float max_m, const DynamicScene& scene, std::vector<RayHit>& hits) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t threads_;
};

}  // namespace flisp::sim

// The static part of a world as triangles, for ray casting: tunnel lining,
// floor (silt), water patches and gates. People move, so they are not in the
// mesh; see world_actors.h.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "components/sim_world/world.h"

namespace flisp::sim {

/// What a ray hit; a LiDAR model decides what each returns.
enum class Surface : uint8_t {
  kNone = 0,
  kWall,    ///< tunnel lining above the floor
  kFloor,   ///< invert or silt floor
  kWater,   ///< floor under water: returns nothing to a LiDAR
  kGate,
  kPerson,
  kVehicle, ///< a robot's body (the UAV seen by the UGV's sensors)
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;   ///< world frame [m]
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise seen from inside the tunnel
  std::vector<Surface> surfaces;           ///< one per triangle
};

/// Meshes the world: the lining every `step_m` of station (finer on arcs when
/// needed) with `sides` vertices around the section, the floor, water patches
/// as kWater floor triangles, and each gate as a slab with its opening.
TriangleMesh build_world_mesh(const World& world, double step_m = 0.5, int sides = 96);

}  // namespace flisp::sim

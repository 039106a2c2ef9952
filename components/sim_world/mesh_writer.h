// Appends vertices and triangles to a TriangleMesh, turning each triangle so
// that it is counter-clockwise seen from a given side (the free space).
#pragma once

#include <Eigen/Core>

#include "components/sim_world/world_mesh.h"

namespace flisp::sim {

class MeshWriter {
 public:
  explicit MeshWriter(TriangleMesh* mesh) : mesh_(mesh) {}

  int add_vertex(const Eigen::Vector3d& point);
  /// A triangle whose normal (counter-clockwise rule) points along `facing`;
  /// degenerate triangles are left out.
  void add_triangle(int a, int b, int c, Surface surface, const Eigen::Vector3d& facing);
  /// The quad a-b-c-d (in order around it) as two triangles.
  void add_quad(int a, int b, int c, int d, Surface surface, const Eigen::Vector3d& facing);

 private:
  TriangleMesh* mesh_;
};

}  // namespace flisp::sim

// Meshes with known geometry for the ray caster and LiDAR tests: a straight
// circular tube along x, axis-aligned boxes (gate slabs), floor rectangles.
#pragma once

#include "components/sim_world/world_mesh.h"

namespace flisp::sim::test {

/// A tube of `radius` around the x axis (y = z = 0) from x0 to x1, `sides`
/// vertices around (a regular polygon inscribed in the circle), open ends.
TriangleMesh tube(double radius, double x0, double x1, int sides, Surface surface = Surface::kWall);
/// An axis-aligned box [min, max].
TriangleMesh box(const Eigen::Vector3d& min, const Eigen::Vector3d& max, Surface surface);
/// A horizontal rectangle at height z, [x0, x1] x [y0, y1].
TriangleMesh rectangle(double z, double x0, double x1, double y0, double y1, Surface surface);
/// Appends `part` to `mesh`.
void append(TriangleMesh& mesh, const TriangleMesh& part);

/// Largest distance between the inscribed polygon of tube() and its circle.
double polygon_error(double radius, int sides);

}  // namespace flisp::sim::test

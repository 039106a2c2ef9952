#include "components/sim_world/mesh_writer.h"

#include <Eigen/Geometry>

namespace flisp::sim {

namespace {
// Twice the area below which a triangle is degenerate [m^2].
constexpr float kMinDoubleAreaM2 = 1e-8f;
}  // namespace

int MeshWriter::add_vertex(const Eigen::Vector3d& point) {
  mesh_->vertices.push_back(point.cast<float>());
  return static_cast<int>(mesh_->vertices.size()) - 1;
}

void MeshWriter::add_triangle(int a, int b, int c, Surface surface, const Eigen::Vector3d& facing) {
  const Eigen::Vector3f& pa = mesh_->vertices[a];
  const Eigen::Vector3f normal = (mesh_->vertices[b] - pa).cross(mesh_->vertices[c] - pa);
  if (normal.norm() < kMinDoubleAreaM2) return;
  if (normal.dot(facing.cast<float>()) < 0.0f) std::swap(b, c);
  mesh_->triangles.emplace_back(a, b, c);
  mesh_->surfaces.push_back(surface);
}

void MeshWriter::add_quad(int a, int b, int c, int d, Surface surface,
                          const Eigen::Vector3d& facing) {
  add_triangle(a, b, c, surface, facing);
  add_triangle(a, c, d, surface, facing);
}

}  // namespace flisp::sim

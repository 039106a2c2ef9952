#include "tests/sim_lidar/test_meshes.h"

#include <cmath>

namespace flisp::sim::test {

namespace {
void add_quad(TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, const Eigen::Vector3d& d, Surface surface) {
  const int first = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3d* v : {&a, &b, &c, &d}) mesh.vertices.push_back(v->cast<float>());
  mesh.triangles.emplace_back(first, first + 1, first + 2);
  mesh.triangles.emplace_back(first, first + 2, first + 3);
  mesh.surfaces.push_back(surface);
  mesh.surfaces.push_back(surface);
}
}  // namespace

TriangleMesh tube(double radius, double x0, double x1, int sides, Surface surface) {
  TriangleMesh mesh;
  const int rings = std::max(2, static_cast<int>(std::ceil((x1 - x0) / 10.0)) + 1);
  for (int r = 0; r < rings; ++r) {
    const double x = x0 + (x1 - x0) * r / (rings - 1);
    for (int s = 0; s < sides; ++s) {
      const double angle = 2.0 * M_PI * s / sides;
      mesh.vertices.emplace_back(static_cast<float>(x), static_cast<float>(radius * std::cos(angle)),
                                 static_cast<float>(radius * std::sin(angle)));
    }
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < sides; ++s) {
      const int a = r * sides + s;
      const int b = r * sides + (s + 1) % sides;
      mesh.triangles.emplace_back(a, b + sides, b);
      mesh.triangles.emplace_back(a, a + sides, b + sides);
      mesh.surfaces.push_back(surface);
      mesh.surfaces.push_back(surface);
    }
  }
  return mesh;
}

TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Surface surface) {
  TriangleMesh mesh;
  auto corner = [&](int i) {
    return Eigen::Vector3d((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                           (i & 4) ? hi.z() : lo.z());
  };
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    add_quad(mesh, corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3]), surface);
  }
  return mesh;
}

TriangleMesh rectangle(double z, double x0, double x1, double y0, double y1, Surface surface) {
  TriangleMesh mesh;
  add_quad(mesh, {x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, surface);
  return mesh;
}

void append(TriangleMesh& mesh, const TriangleMesh& part) {
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const Eigen::Vector3i& t : part.triangles) {
    mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
  mesh.surfaces.insert(mesh.surfaces.end(), part.surfaces.begin(), part.surfaces.end());
}

double polygon_error(double radius, int sides) { return radius * (1.0 - std::cos(M_PI / sides)); }

}  // namespace flisp::sim::test

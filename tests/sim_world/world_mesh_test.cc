// The world's triangle mesh: on the section, tagged, wound towards the inside, without cracks.
#include "components/sim_world/world_mesh.h"

#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "components/sim_world/section_profile.h"
#include "components/sim_world/world_queries.h"
#include "tests/sim_world/test_worlds.h"

namespace flisp::sim {
namespace {

using test::arc;
using test::straight;

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d corner(const TriangleMesh& mesh, int triangle, int k) {
  return mesh.vertices[mesh.triangles[triangle][k]].cast<double>();
}

Eigen::Vector3d normal_of(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3d a = corner(mesh, t, 0);
  return (corner(mesh, t, 1) - a).cross(corner(mesh, t, 2) - a);
}

double area(const TriangleMesh& mesh, int t) { return 0.5 * normal_of(mesh, t).norm(); }

// (station, lateral, height above the invert) of a world point.
Eigen::Vector3d section_coordinates(const WorldQueries& queries, const Eigen::Vector3d& p) {
  const TunnelCoordinates at = queries.locate(p);
  return {at.station_m, at.lateral_m,
          p.z() - queries.centreline_point(at.station_m).z() + queries.world().section.silt_depth_m};
}

World sample_world(CrossSection::Shape shape, double silt) {
  World world = test::tunnel({straight(20.0), arc(40.0, 30.0, true), arc(60.0, 20.0, false)});
  world.section.shape = shape;
  world.section.silt_depth_m = silt;
  world.slope = 0.02;
  world.water.push_back({5.0, 12.0, -1.5, 1.0, 0.3});
  Gate gate;
  gate.name = "g";
  gate.station_m = 30.0;
  gate.opening_lateral_m = 0.5;
  world.gates.push_back(gate);
  return world;
}

TEST_CASE("every lining vertex is on the section; triangles are tagged and face inwards", "[mesh]") {
  for (const auto& [shape, silt] :
       {std::pair{CrossSection::Shape::kCircular, 0.0}, std::pair{CrossSection::Shape::kCircular, 1.2},
        std::pair{CrossSection::Shape::kHorseshoe, 0.0}, std::pair{CrossSection::Shape::kHorseshoe, 0.8}}) {
    const World world = sample_world(shape, silt);
    INFO("horseshoe " << (shape == CrossSection::Shape::kHorseshoe) << " silt " << silt);
    const WorldQueries queries(world);
    const SectionProfile profile(world.section);
    const TriangleMesh mesh = build_world_mesh(world, 0.5, 64);
    REQUIRE(mesh.triangles.size() == mesh.surfaces.size());
    std::map<Surface, int> counts;
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
      const Surface surface = mesh.surfaces[t];
      ++counts[surface];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d slh = section_coordinates(queries, corner(mesh, t, k));
        centroid += corner(mesh, t, k) / 3.0;
        if (surface == Surface::kGate) {
          CHECK(profile.nearest_boundary(slh.tail<2>()).distance_m > -1e-4);
          CHECK(slh.z() >= profile.floor_height(slh.y()) - 1e-4);
        } else {
          CHECK(std::abs(profile.nearest_boundary(slh.tail<2>()).distance_m) < 1e-4);
        }
      }
      const Eigen::Vector3d c = section_coordinates(queries, centroid);
      if (surface == Surface::kFloor || surface == Surface::kWater) {
        CHECK(std::abs(c.y()) <= profile.floor_half_width_m() + 1e-6);
        CHECK(normal_of(mesh, t).normalized().z() > 0.8);
      }
      if (surface == Surface::kWall) {
        CHECK((std::abs(c.y()) > profile.floor_half_width_m() - 1e-3 || c.z() > profile.axis_height_m()));
      }
      if (surface != Surface::kGate) {
        // Counter-clockwise seen from inside: the normal points at the axis.
        const Eigen::Vector3d axis = queries.point_at(c.x(), 0.0, 0.0) +
                                     Eigen::Vector3d(0.0, 0.0, profile.axis_height_m() - silt);
        CHECK(normal_of(mesh, t).dot(axis - centroid) > 0.0);
      }
    }
    CHECK(counts[Surface::kWall] > 0);
    CHECK(counts[Surface::kFloor] > 0);
    CHECK(counts[Surface::kWater] > 0);
    CHECK(counts[Surface::kGate] > 0);
    CHECK(counts[Surface::kPerson] == 0);
  }
}

TEST_CASE("the lining has no cracks: only the end rings are open edges", "[mesh]") {
  World world = sample_world(CrossSection::Shape::kCircular, 0.0);
  world.gates.clear();
  const TriangleMesh mesh = build_world_mesh(world, 0.7, 48);
  const WorldQueries queries(world);
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  int open = 0;
  for (const auto& [edge, uses] : edges) {
    CHECK(uses <= 2);
    if (uses == 1) {
      ++open;
      for (int v : {edge.first, edge.second}) {
        const double s = queries.locate(mesh.vertices[v].cast<double>()).station_m;
        CHECK((std::abs(s) < 1e-3 || std::abs(s - world.end_station_m()) < 1e-3));
      }
    }
  }
  CHECK(open > 0);
  // Consistent winding: each shared edge is used once in each direction.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, uses] : directed) CHECK(uses == 1);
}

TEST_CASE("a water patch replaces its floor area", "[mesh]") {
  World world = test::tunnel({straight(50.0)});
  world.water.push_back({10.0, 17.5, -2.0, 1.0, 0.3});
  const TriangleMesh mesh = build_world_mesh(world, 0.5, 96);
  double water = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.surfaces[t] == Surface::kWater) water += area(mesh, static_cast<int>(t));
  }
  const double r = 6.5;
  const double across = r * (std::asin(1.0 / r) - std::asin(-2.0 / r));  // along the curved invert
  CHECK(water == Approx(7.5 * across).epsilon(0.005));

  world.section.silt_depth_m = 1.0;
  const TriangleMesh silted = build_world_mesh(world, 0.5, 96);
  double flat_water = 0.0;
  for (std::size_t t = 0; t < silted.triangles.size(); ++t) {
    if (silted.surfaces[t] == Surface::kWater) flat_water += area(silted, static_cast<int>(t));
  }
  CHECK(flat_water == Approx(7.5 * 3.0).epsilon(1e-6));
}

TEST_CASE("a gate's faces are the section less its opening", "[mesh]") {
  for (double opening : {0.0, 4.0}) {
    World world = test::tunnel({straight(60.0)});
    world.section.silt_depth_m = 0.5;
    Gate gate;
    gate.station_m = 20.0;
    gate.opening_width_m = opening;
    gate.opening_height_m = 3.0;
    world.gates.push_back(gate);
    const TriangleMesh mesh = build_world_mesh(world, 0.5, 192);
    double upstream = 0.0, downstream = 0.0, lintel = 0.0;
    for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
      if (mesh.surfaces[t] != Surface::kGate) continue;
      const Eigen::Vector3d n = normal_of(mesh, t).normalized();
      if (n.x() < -0.999) upstream += area(mesh, t);
      if (n.x() > 0.999) downstream += area(mesh, t);
      if (n.z() < -0.999) lintel += area(mesh, t);
    }
    const double r = 6.5, below = r - 0.5;  // the silt's depth below the axis
    const double segment = r * r * std::acos(below / r) - below * std::sqrt(r * r - below * below);
    const double face = kPi * r * r - segment - opening * 3.0;
    INFO("opening " << opening);
    CHECK(upstream == Approx(face).epsilon(0.002));
    CHECK(downstream == Approx(face).epsilon(0.002));
    CHECK(lintel == Approx(opening * 0.5).margin(1e-6));
  }
}

TEST_CASE("a 1.2 km tunnel meshes quickly into a reasonable size", "[mesh]") {
  World world = test::tunnel({straight(60.0), arc(100.0, 40.0, true), straight(1070.0)});
  const auto start = std::chrono::steady_clock::now();
  const TriangleMesh mesh = build_world_mesh(world);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double bytes = mesh.vertices.size() * sizeof(Eigen::Vector3f) +
                       mesh.triangles.size() * (sizeof(Eigen::Vector3i) + sizeof(Surface));
  INFO("triangles " << mesh.triangles.size() << ", " << seconds << " s");
  CHECK(mesh.triangles.size() > 400000);
  CHECK(mesh.triangles.size() < 700000);
  CHECK(bytes < 100e6);
  CHECK(seconds < 10.0);
}

}  // namespace
}  // namespace flisp::sim

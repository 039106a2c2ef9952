// The ray caster against analytic answers: a circular tube (mesh, Embree),
// people cylinders and vehicle boxes (analytic), nearest of both.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include <Eigen/Geometry>

#include "components/sim_raycast/ray_caster.h"
#include "tests/sim_lidar/test_meshes.h"

namespace flisp::sim::test {
namespace {

constexpr double kRadius = 6.5;
constexpr int kSides = 720;

// Exact distance from o (inside) along unit d to the circle y^2 + z^2 = R^2.
double chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double radius) {
  const double a = d.y() * d.y() + d.z() * d.z();
  const double b = o.y() * d.y() + o.z() * d.z();
  const double c = o.y() * o.y() + o.z() * o.z() - radius * radius;
  return (-b + std::sqrt(b * b - a * c)) / a;
}

const RayCaster& tube_caster() {
  static const RayCaster caster(tube(kRadius, -200.0, 200.0, kSides));
  return caster;
}

std::vector<Ray> random_rays(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<Ray> rays;
  while (rays.size() < n) {
    const Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
    // Steep enough to meet the wall within 60 m of the origin.
    if (d.norm() < 0.1f || std::hypot(d.y(), d.z()) < 0.2f * d.norm()) continue;
    rays.push_back(Ray{Eigen::Vector3f(unit(rng) * 3.0f, unit(rng) * 3.0f, unit(rng) * 3.0f),
                       d.normalized()});
  }
  return rays;
}

TEST_CASE("rays inside a tube meet its wall at the exact chord", "[sim_raycast]") {
  const std::vector<Ray> rays = random_rays(1003, 1);  // not a multiple of the packet size
  std::vector<RayHit> hits;
  tube_caster().cast(rays, 0.0f, 200.0f, {}, hits);
  REQUIRE(hits.size() == rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector3d o = rays[i].origin.cast<double>();
    const Eigen::Vector3d d = rays[i].direction.cast<double>();
    const double expected = chord(o, d, kRadius);
    INFO("ray " << i);
    REQUIRE(hits[i].surface == Surface::kWall);
    CHECK(hits[i].distance_m == Approx(expected).margin(polygon_error(kRadius, kSides) / 0.2 + 1e-4));
    // The normal faces the ray and is radial.
    const Eigen::Vector3d p = o + d * hits[i].distance_m;
    const Eigen::Vector3d inward = -Eigen::Vector3d(0.0, p.y(), p.z()).normalized();
    CHECK(hits[i].normal.cast<double>().dot(inward) > 0.9999);
    CHECK(hits[i].normal.norm() == Approx(1.0f).margin(1e-5));
  }
}

TEST_CASE("min and max distance bound the hits", "[sim_raycast]") {
  const std::vector<Ray> rays{Ray{{0, 0, 0}, {0, 1, 0}}, Ray{{0, 0, 0}, {0, 0, -1}}};
  std::vector<RayHit> hits;
  tube_caster().cast(rays, 0.0f, 6.0f, {}, hits);
  CHECK(std::isinf(hits[0].distance_m));
  CHECK(hits[0].surface == Surface::kNone);
  tube_caster().cast(rays, 7.0f, 100.0f, {}, hits);  // the wall at 6.5 is nearer than min
  CHECK(std::isinf(hits[1].distance_m));
  tube_caster().cast(rays, 0.0f, 100.0f, {}, hits);
  CHECK(hits[1].distance_m == Approx(kRadius).margin(1e-3));
  CHECK(hits[1].surface == Surface::kWall);
  CHECK(hits[1].normal.z() == Approx(1.0f).margin(1e-4));
}

TEST_CASE("a person cylinder is hit on its side and caps, nearest of mesh and bodies",
          "[sim_raycast]") {
  DynamicScene scene;
  scene.people.push_back(Cylinder{{5.0, 0.0, -1.0}, 0.25, 1.8});
  std::vector<Ray> rays{
      Ray{{0, 0, 0}, {1, 0, 0}},                                         // side, head-on
      Ray{{0, 0.2f, 0}, {1, 0, 0}},                                      // side, off-centre
      Ray{{5.0f, 0.1f, 3.0f}, {0, 0, -1}},                               // top cap from above
      Ray{{5.0f, 0.0f, -3.0f}, {0, 0, 1}},                               // bottom cap from below
      Ray{{0, 0.3f, 0}, {1, 0, 0}},                                      // passes beside
      Ray{{0, 0, 1.0f}, {1, 0, 0}},                                      // passes above
  };
  std::vector<RayHit> hits;
  tube_caster().cast(rays, 0.0f, 200.0f, scene, hits);
  CHECK(hits[0].surface == Surface::kPerson);
  CHECK(hits[0].distance_m == Approx(4.75).margin(1e-5));
  CHECK(hits[0].normal.x() == Approx(-1.0f).margin(1e-5));
  CHECK(hits[1].distance_m == Approx(5.0 - std::sqrt(0.25 * 0.25 - 0.2 * 0.2)).margin(1e-5));
  CHECK(hits[2].surface == Surface::kPerson);
  CHECK(hits[2].distance_m == Approx(3.0 - 0.8).margin(1e-5));
  CHECK(hits[2].normal.z() == Approx(1.0f));
  CHECK(hits[3].distance_m == Approx(2.0).margin(1e-5));
  CHECK(hits[3].normal.z() == Approx(-1.0f));
  for (int i : {4, 5}) {
    CHECK(hits[static_cast<std::size_t>(i)].surface == Surface::kNone);  // along the axis: open ends
  }
  // A person beyond the wall stays hidden.
  scene.people[0].base = Eigen::Vector3d(0.0, 8.0, -1.0);
  tube_caster().cast({Ray{{0, 0, 0}, {0, 1, 0}}}, 0.0f, 200.0f, scene, hits);
  CHECK(hits[0].surface == Surface::kWall);
  CHECK(hits[0].distance_m == Approx(kRadius).margin(1e-3));
}

TEST_CASE("an oriented box is hit on the face it is seen from", "[sim_raycast]") {
  DynamicScene scene;
  OrientedBox uav;
  uav.centre = Eigen::Vector3d(4.0, 0.0, 0.0);
  uav.rotation = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  uav.half_extents = Eigen::Vector3d(0.3, 0.3, 0.125);
  scene.vehicles.push_back(uav);
  std::vector<RayHit> hits;
  tube_caster().cast({Ray{{0, 0, 0}, {1, 0, 0}}, Ray{{4.0f, 0, 3.0f}, {0, 0, -1}},
                      Ray{{0, 0, 0.2f}, {1, 0, 0}}},
                     0.0f, 200.0f, scene, hits);
  CHECK(hits[0].surface == Surface::kVehicle);
  CHECK(hits[0].distance_m == Approx(4.0 - 0.3 * std::sqrt(2.0)).margin(1e-5));  // the corner
  CHECK(hits[1].distance_m == Approx(3.0 - 0.125).margin(1e-5));
  CHECK(hits[1].normal.z() == Approx(1.0f).margin(1e-5));
  CHECK(hits[2].surface == Surface::kNone);  // above it
  // From inside, the far face (as a closed mesh would be).
  tube_caster().cast({Ray{{4.0f, 0, 0}, {0, 0, 1}}}, 0.0f, 200.0f, scene, hits);
  CHECK(hits[0].distance_m == Approx(0.125).margin(1e-5));
  CHECK(hits[0].normal.z() == Approx(-1.0f).margin(1e-5));
}

TEST_CASE("concurrent casts give the same hits", "[sim_raycast]") {
  const std::vector<Ray> rays = random_rays(20000, 2);
  DynamicScene scene;
  scene.people.push_back(Cylinder{{1.0, 1.0, -2.0}, 0.4, 1.8});
  std::vector<RayHit> reference;
  tube_caster().cast(rays, 0.0f, 200.0f, scene, reference);
  std::vector<std::vector<RayHit>> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] { tube_caster().cast(rays, 0.0f, 200.0f, scene, result); });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) {
    REQUIRE(result.size() == reference.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      REQUIRE(result[i].distance_m == reference[i].distance_m);
      REQUIRE(result[i].surface == reference[i].surface);
    }
  }
}

TEST_CASE("a caster with worker threads gives the hits of one thread, for any ray count",
          "[sim_raycast]") {
  static const RayCaster threaded(tube(kRadius, -200.0, 200.0, kSides), 3);
  DynamicScene scene;
  scene.people.push_back(Cylinder{{1.0, 1.0, -2.0}, 0.4, 1.8});
  // Fewer rays than one worker's share, not a whole packet, and a full OS1 sweep.
  for (const std::size_t count : {std::size_t{5}, std::size_t{1000}, std::size_t{20001},
                                  std::size_t{65536}}) {
    const std::vector<Ray> rays = random_rays(count, 3);
    std::vector<RayHit> reference, result;
    tube_caster().cast(rays, 0.0f, 200.0f, scene, reference);
    threaded.cast(rays, 0.0f, 200.0f, scene, result);
    REQUIRE(result.size() == count);
    for (std::size_t i = 0; i < count; ++i) {
      REQUIRE(result[i].distance_m == reference[i].distance_m);
      REQUIRE(result[i].surface == reference[i].surface);
      REQUIRE(result[i].normal == reference[i].normal);
    }
  }
}

TEST_CASE("bad meshes are refused with the reason; an empty mesh hits nothing", "[sim_raycast]") {
  TriangleMesh mesh = box({0, 0, 0}, {1, 1, 1}, Surface::kGate);
  mesh.surfaces.pop_back();
  CHECK_THROWS_WITH(RayCaster(mesh), Catch::Contains("12 triangles but 11 surfaces"));
  mesh = box({0, 0, 0}, {1, 1, 1}, Surface::kGate);
  mesh.triangles[3] = Eigen::Vector3i(0, 1, 24);
  CHECK_THROWS_WITH(RayCaster(mesh), Catch::Contains("triangle 3 indexes a vertex outside 0..23"));
  const RayCaster empty{TriangleMesh{}};
  std::vector<RayHit> hits;
  empty.cast({Ray{{0, 0, 0}, {1, 0, 0}}}, 0.0f, 100.0f, {}, hits);
  CHECK(hits[0].surface == Surface::kNone);
}

}  // namespace
}  // namespace flisp::sim::test

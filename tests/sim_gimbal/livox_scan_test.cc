// The Mid-70 model: the rosette stays in its 70.4 degree cone and covers more
// of it the longer it integrates; its beams return from the tunnel and from
// the UAV's box at the ranges geometry says; same seed, same points.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "components/sim_gimbal/line_of_sight.h"
#include "components/sim_gimbal/livox_scan.h"
#include "components/sim_world/world_mesh.h"

namespace flisp::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Fraction of the cone's 0.25-degree cells (in the plane of off-axis angles,
// those wholly inside the field) visited by the first `points` directions.
double coverage(const RosettePattern& pattern, uint64_t points) {
  const double cell = 0.25;
  const double half = 0.5 * pattern.params().field_of_view_deg;
  auto inside = [&](int y, int z) { return std::hypot(y + 0.5, z + 0.5) * cell < half - cell; };
  std::set<std::pair<int, int>> visited;
  for (uint64_t i = 0; i < points; ++i) {
    const Eigen::Vector3f d = pattern.direction(i);
    const double off = std::acos(std::min(1.0, static_cast<double>(d.x()))) / kDeg;
    const double around = std::atan2(d.z(), d.y());
    const int y = static_cast<int>(std::floor(off * std::cos(around) / cell));
    const int z = static_cast<int>(std::floor(off * std::sin(around) / cell));
    if (inside(y, z)) visited.insert({y, z});
  }
  int cells = 0;
  for (int y = -200; y < 200; ++y) {
    for (int z = -200; z < 200; ++z) cells += inside(y, z);
  }
  return static_cast<double>(visited.size()) / cells;
}

TEST_CASE("the rosette stays within the 70.4 degree cone and reaches its edge and centre",
          "[sim_gimbal]") {
  const RosettePattern pattern{RosetteParams{}};
  double widest = 0.0, narrowest = 90.0;
  for (uint64_t i = 0; i < 100000; ++i) {
    const Eigen::Vector3f d = pattern.direction(i);
    REQUIRE(d.norm() == Approx(1.0).margin(1e-5));
    const double off = std::acos(std::min(1.0, static_cast<double>(d.x()))) / kDeg;
    widest = std::max(widest, off);
    narrowest = std::min(narrowest, off);
  }
  CHECK(widest <= 35.2 + 1e-3);
  CHECK(widest > 35.1);
  CHECK(narrowest < 0.5);
}

TEST_CASE("coverage of the field grows with integration time (non-repetitive)",
          "[sim_gimbal]") {
  const RosettePattern pattern{RosetteParams{}};
  const double c01 = coverage(pattern, 10000);    // one 0.1 s frame
  const double c05 = coverage(pattern, 50000);
  const double c10 = coverage(pattern, 100000);   // 1 s
  const double c30 = coverage(pattern, 300000);
  INFO("coverage 0.1 s " << c01 << ", 0.5 s " << c05 << ", 1 s " << c10 << ", 3 s " << c30);
  // Like Livox's published curves: a sparse frame, nearly all of the field within a second.
  CHECK(c01 > 0.1);
  CHECK(c01 < 0.3);
  CHECK(c05 > 0.5);
  CHECK(c10 > 0.8);
  CHECK(c30 > 0.97);
  CHECK(c05 > c01);
  CHECK(c10 > c05);
  CHECK(c30 > c10);
  // Successive frames trace different petals.
  CHECK((pattern.direction(0) - pattern.direction(10000)).norm() > 1e-3);
}

// A straight circular tunnel 8 m across along +x, from a world.
const TriangleMesh& tunnel_mesh() {
  static const TriangleMesh mesh = [] {
    World w;
    w.name = "livox_test";
    w.section.diameter_m = 8.0;
    Segment s;
    s.length_m = 80.0;
    w.segments = {s};
    return build_world_mesh(w);
  }();
  return mesh;
}

Eigen::Isometry3d sensor_at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(p);
  return t;
}

TEST_CASE("beams return from the tunnel lining and from the UAV's box", "[sim_gimbal]") {
  const RayCaster caster(tunnel_mesh());
  LivoxParams params;
  params.range_noise_m = 0.02;
  const LivoxScanner scanner(params);
  REQUIRE(scanner.points_per_frame() == 10000);
  const Eigen::Vector3d sensor(10.0, 0.0, 2.0);
  // The UAV 5 m ahead on the boresight, its rear face 4.75 m away.
  OrientedBox uav;
  uav.centre = sensor + Eigen::Vector3d(5.0, 0.0, 0.0);
  uav.half_extents = {0.25, 0.25, 0.08};
  DynamicScene scene;
  scene.vehicles = {uav};

  int on_uav = 0, on_wall = 0;
  for (uint64_t frame = 0; frame < 5; ++frame) {
    const std::vector<LivoxPoint> points = scanner.scan(frame, sensor_at(sensor), caster, scene);
    for (const LivoxPoint& p : points) {
      const double r = p.position.norm();
      const double off = std::acos(std::min(1.0, static_cast<double>(p.position.x()) / r));
      REQUIRE(off <= 35.2 * kDeg + 1e-4);
      REQUIRE(p.intensity >= 0.0f);
      REQUIRE(p.intensity <= 255.0f);
      if (p.surface == Surface::kVehicle) {
        ++on_uav;
        CHECK(p.position.x() == Approx(4.75).margin(0.1));  // 5 sigma of the noise
        CHECK(std::abs(p.position.y()) <= 0.26f);
        CHECK(std::abs(p.position.z()) <= 0.09f);
      } else {
        ++on_wall;
        // Every other return lies on the lining (radius 4 about the axis at z = 4).
        const Eigen::Vector3d world = sensor + p.position.cast<double>();
        CHECK(std::hypot(world.y(), world.z() - 4.0) == Approx(4.0).margin(0.15));
      }
    }
  }
  // The box covers about 0.5 x 0.16 m at 4.75 m: ~0.0035 sr of the cone's ~1.14 sr,
  // and the rosette is densest near its centre.
  CHECK(on_uav > 50);
  CHECK(on_wall > 40000);
}

TEST_CASE("the same seed and frame give the same points; another seed other noise",
          "[sim_gimbal]") {
  const RayCaster caster(tunnel_mesh());
  LivoxParams params;
  const DynamicScene scene;
  const Eigen::Isometry3d pose = sensor_at({20.0, 0.5, 2.0});
  const auto a = LivoxScanner(params).scan(3, pose, caster, scene);
  const auto b = LivoxScanner(params).scan(3, pose, caster, scene);
  params.seed = 99;
  const auto c = LivoxScanner(params).scan(3, pose, caster, scene);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == c.size());
  bool all_same = true, any_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all_same = all_same && a[i].position == b[i].position && a[i].intensity == b[i].intensity;
    any_differs = any_differs || a[i].position != c[i].position;
  }
  CHECK(all_same);
  CHECK(any_differs);
}

TEST_CASE("line of sight: clear in the tunnel, blocked by a person", "[sim_gimbal]") {
  const RayCaster caster(tunnel_mesh());
  DynamicScene scene;
  CHECK(line_of_sight(caster, scene, {5.0, 0.0, 1.2}, {12.0, 0.0, 3.0}));
  Cylinder person;
  person.base = {8.0, 0.0, 0.0};
  scene.people = {person};
  CHECK_FALSE(line_of_sight(caster, scene, {5.0, 0.0, 1.2}, {12.0, 0.0, 1.5}));
  CHECK_FALSE(line_of_sight(caster, DynamicScene{}, {5.0, 0.0, 1.2}, {12.0, 0.0, 9.0}));  // through the crown
}

}  // namespace
}  // namespace flisp::sim

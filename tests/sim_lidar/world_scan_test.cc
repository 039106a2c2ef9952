// The simulated OS1-64 in meshes of real world files (components/sim_world):
// a gate stops the beams at its station except through its opening, a water
// patch returns nothing, a person stands where the world puts them.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/sim_lidar/os1_model.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"

namespace flisp::sim::test {
namespace {

constexpr char kTunnel[] =
    "name: scan_test\n"
    "section: {shape: circular, diameter_m: 13}\n"
    "segments:\n"
    "  - {type: straight, length_m: 100}\n";

Os1Config sensor() {
  Os1Config config;
  config.noise_near_m = 0.0;
  config.noise_far_m = 0.0;
  config.mount.translation() = Eigen::Vector3d(0.0, 0.0, 1.1);
  return config;
}

// Every valid return of one noiseless sweep from station 10 on the floor
// centreline, in the world frame.
std::vector<Eigen::Vector3d> world_points(const World& world) {
  const RayCaster caster(build_world_mesh(world));
  const Os1Model model(sensor());
  VehicleMotion vehicle;
  vehicle.pose.translation() = Eigen::Vector3d(10.0, 0.0, 0.0);
  DynamicScene scene;
  scene.people = people_at(world, 0.0);
  const Os1Scan scan = model.scan(caster, scene, vehicle, 0, 0);
  std::vector<Eigen::Vector3d> points;
  const Eigen::Isometry3d lidar = vehicle.pose * model.config().mount;
  for (const Os1Return& pixel : scan.returns) {
    if (pixel.valid()) points.push_back(lidar * pixel.point.cast<double>());
  }
  return points;
}

TEST_CASE("a world's gate stops the beams at its station, its opening lets them through",
          "[sim_lidar]") {
  const World world = parse_world(std::string(kTunnel) +
                                      "gates:\n  - {name: g, station_m: 30, thickness_m: 0.5, "
                                      "opening_width_m: 4, opening_height_m: 3.5}\n",
                                  "gate.yaml");
  int on_face = 0, inside_slab = 0, through = 0, through_outside_opening = 0;
  for (const Eigen::Vector3d& p : world_points(world)) {
    if (std::abs(p.x() - 30.0) < 0.01) ++on_face;
    // Within the slab's thickness only the opening's own faces (its sides, its
    // lintel) and the floor under it can be seen.
    const bool on_opening = std::abs(std::abs(p.y()) - 2.0) < 0.01 || std::abs(p.z() - 3.5) < 0.01 ||
                            p.z() < 0.35;
    if (p.x() > 30.05 && p.x() < 30.45 && !on_opening) ++inside_slab;
    if (p.x() > 30.6) {
      ++through;
      // Beyond the gate only what the opening framed from the sensor: project
      // back onto the gate's face along the ray from the LiDAR.
      const Eigen::Vector3d origin(10.0, 0.0, 1.1);
      const Eigen::Vector3d at_face = origin + (p - origin) * ((30.0 - origin.x()) / (p.x() - origin.x()));
      if (std::abs(at_face.y()) > 2.0 + 0.05 || at_face.z() > 3.5 + 0.05) ++through_outside_opening;
    }
  }
  CHECK(on_face > 1000);
  CHECK(inside_slab == 0);
  CHECK(through > 100);
  CHECK(through_outside_opening == 0);
}

TEST_CASE("a world's water patch returns nothing; dry floor there does", "[sim_lidar]") {
  auto floor_returns = [](const World& world) {
    int n = 0;
    for (const Eigen::Vector3d& p : world_points(world)) {
      n += p.x() > 14.0 && p.x() < 20.0 && std::abs(p.y()) < 1.5 && p.z() < 0.3;
    }
    return n;
  };
  const World dry = parse_world(kTunnel, "dry.yaml");
  const World wet = parse_world(std::string(kTunnel) +
                                    "water:\n  - {station_start_m: 13, station_end_m: 21, "
                                    "lateral_min_m: -2, lateral_max_m: 2}\n",
                                "wet.yaml");
  CHECK(floor_returns(dry) > 200);
  CHECK(floor_returns(wet) == 0);
}

TEST_CASE("a world's person is seen where people_at puts them", "[sim_lidar]") {
  const World world = parse_world(std::string(kTunnel) +
                                      "people:\n  - {name: p, station_m: 20, lateral_m: 1.0}\n",
                                  "person.yaml");
  const Cylinder person = people_at(world, 0.0).at(0);
  int on_person = 0;
  for (const Eigen::Vector3d& p : world_points(world)) {
    const double radial = std::hypot(p.x() - person.base.x(), p.y() - person.base.y());
    if (std::abs(radial - person.radius_m) < 0.01 && p.z() > person.base.z() &&
        p.z() < person.base.z() + person.height_m + 0.01) {
      ++on_person;
    }
  }
  CHECK(on_person > 50);
}

}  // namespace
}  // namespace flisp::sim::test

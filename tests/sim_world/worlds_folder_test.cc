// Every world in config/worlds/ loads, meshes and places its vehicles inside the tunnel.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"

namespace flisp::sim {
namespace {

std::vector<std::filesystem::path> world_files() {
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  const std::filesystem::path folder =
      std::filesystem::path(source != nullptr ? source : FLISP_SOURCE_DIR_FALLBACK) / "config" / "worlds";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_CASE("every world in config/worlds loads", "[worlds]") {
  const std::vector<std::filesystem::path> files = world_files();
  // The nine scenarios of the paper's Table I (gate forward and reverse: two files),
  // the field site, and more.
  CHECK(files.size() >= 11);
  for (const auto& file : files) {
    INFO(file.string());
    World world;
    REQUIRE_NOTHROW(world = load_world_file(file.string()));
    CHECK(world.name == file.stem().string());
    CHECK_FALSE(world.description.empty());
    const TriangleMesh mesh = build_world_mesh(world, 2.0, 32);
    CHECK_FALSE(mesh.triangles.empty());
    const WorldQueries queries(world);
    const Eigen::Vector3d ugv = queries.point_at(world.ugv_start.station_m, world.ugv_start.lateral_m, 0.5);
    CHECK_FALSE(queries.sphere_contact(ugv, 0.4, 0.0));
    const Eigen::Vector3d uav =
        queries.point_at(world.uav_start.station_m, world.uav_start.lateral_m, world.uav_start.height_m);
    CHECK_FALSE(queries.sphere_contact(uav, 0.3, 0.0));
  }
}

TEST_CASE("the shipped worlds have the scenarios' features", "[worlds]") {
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  const std::string folder = std::string(source != nullptr ? source : FLISP_SOURCE_DIR_FALLBACK) + "/config/worlds/";
  const World field = load_world_file(folder + "field_site.yaml");
  CHECK(field.end_station_m() == Approx(1200.0).margin(0.01));
  CHECK(field.gates.size() == 2);
  const World forward = load_world_file(folder + "sluice_gate.yaml");
  const World reverse = load_world_file(folder + "sluice_gate_reverse.yaml");
  REQUIRE(forward.gates.size() == 1);
  CHECK(forward.ugv_start.station_m < forward.gates[0].station_m);
  CHECK(reverse.ugv_start.station_m > reverse.gates[0].station_m + reverse.gates[0].thickness_m);
  CHECK(reverse.ugv_start.heading_rad == Approx(3.14159265358979323846));
  CHECK(forward.uav_start.height_m > forward.gates[0].opening_height_m);
  CHECK(load_world_file(folder + "straight_several_people.yaml").people.size() >= 2);
  CHECK(load_world_file(folder + "curve_several_people.yaml").people.size() >= 2);
}

}  // namespace
}  // namespace flisp::sim

#include "components/sim_world/world_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/sim_world/centreline.h"
#include "components/sim_world/gate_mesh.h"
#include "components/sim_world/mesh_writer.h"
#include "components/sim_world/section_profile.h"

namespace flisp::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
// On arcs, consecutive rings turn by at most this much, so that the outer wall's
// chords stay short on tight curves.
constexpr double kMaxRingTurnRad = 1.0 * kPi / 180.0;
// Stations closer than this are one ring.
constexpr double kSameStationM = 1e-3;

// Stations of the rings: every step along each segment, and exactly at every
// segment end, gate face and water patch end.
std::vector<double> ring_stations(const World& world, double step_m) {
  std::vector<double> stations{0.0};
  double start = 0.0;
  for (const Segment& segment : world.segments) {
    double step = step_m;
    if (segment.kind == Segment::Kind::kArc) step = std::min(step, segment.radius_m * kMaxRingTurnRad);
    const int steps = std::max(1, static_cast<int>(std::ceil(segment.length_m / step)));
    for (int i = 1; i <= steps; ++i) stations.push_back(start + segment.length_m * i / steps);
    start += segment.length_m;
  }
  for (const Gate& gate : world.gates) {
    stations.push_back(gate.station_m);
    stations.push_back(gate.station_m + gate.thickness_m);
  }
  for (const WaterPatch& patch : world.water) {
    stations.push_back(patch.station_start_m);
    stations.push_back(patch.station_end_m);
  }
  std::sort(stations.begin(), stations.end());
  stations.erase(std::unique(stations.begin(), stations.end(),
                             [](double a, double b) { return b - a < kSameStationM; }),
                 stations.end());
  return stations;
}

Surface floor_surface(const World& world, double station_m, double lateral_m) {
  for (const WaterPatch& patch : world.water) {
    if (station_m > patch.station_start_m && station_m < patch.station_end_m &&
        lateral_m > patch.lateral_min_m && lateral_m < patch.lateral_max_m) {
      return Surface::kWater;
    }
  }
  return Surface::kFloor;
}

}  // namespace

TriangleMesh build_world_mesh(const World& world, double step_m, int sides) {
  if (!(step_m > 0.0) || sides < 8 || world.segments.empty()) {
    throw std::invalid_argument("build_world_mesh: needs step_m > 0, sides >= 8 and a segment");
  }
  const Centreline centreline(world.segments, world.slope);
  const SectionProfile profile(world.section);
  std::vector<double> floor_breaks;
  for (const WaterPatch& patch : world.water) {
    floor_breaks.push_back(patch.lateral_min_m);
    floor_breaks.push_back(patch.lateral_max_m);
  }
  const SectionProfile::Ring ring = profile.ring(sides, floor_breaks);
  const std::vector<double> stations = ring_stations(world, step_m);
  const int ring_size = static_cast<int>(ring.points.size());
  const double silt = profile.silt_m();

  TriangleMesh mesh;
  mesh.vertices.reserve(stations.size() * ring_size);
  mesh.triangles.reserve(2 * (stations.size() - 1) * ring_size);
  mesh.surfaces.reserve(mesh.triangles.capacity());
  MeshWriter writer(&mesh);
  for (double station : stations) {
    for (const Eigen::Vector2d& p : ring.points) {
      writer.add_vertex(centreline.to_world(station, p.x(), p.y() - silt));
    }
  }
  for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
    const double middle = 0.5 * (stations[i] + stations[i + 1]);
    const Eigen::Vector3d axis =
        centreline.to_world(middle, 0.0, profile.axis_height_m() - silt);
    const int here = static_cast<int>(i) * ring_size;
    const int next = here + ring_size;
    for (int j = 0; j < ring_size; ++j) {
      const int k = (j + 1) % ring_size;
      const Surface surface =
          j < ring.floor_edges
              ? floor_surface(world, middle, 0.5 * (ring.points[j].x() + ring.points[k].x()))
              : Surface::kWall;
      const Eigen::Vector3d corner = mesh.vertices[here + j].cast<double>();
      writer.add_quad(here + j, here + k, next + k, next + j, surface, axis - corner);
    }
  }
  for (const Gate& gate : world.gates) add_gate_mesh(gate, centreline, profile, ring, &writer);
  return mesh;
}

}  // namespace flisp::sim

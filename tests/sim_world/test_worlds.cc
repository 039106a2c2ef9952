#include "tests/sim_world/test_worlds.h"

#include <utility>

namespace flisp::sim::test {

Segment straight(double length_m) {
  Segment segment;
  segment.kind = Segment::Kind::kStraight;
  segment.length_m = length_m;
  return segment;
}

Segment arc(double radius_m, double angle_deg, bool left) {
  Segment segment;
  segment.kind = Segment::Kind::kArc;
  segment.radius_m = radius_m;
  segment.angle_rad = angle_deg * 3.14159265358979323846 / 180.0;
  segment.length_m = radius_m * segment.angle_rad;
  segment.left = left;
  return segment;
}

World tunnel(std::vector<Segment> segments) {
  World world;
  world.name = "test";
  world.segments = std::move(segments);
  return world;
}

Eigen::Vector3d in_section(const WorldQueries& queries, double station_m, double lateral_m,
                           double height_m) {
  const Eigen::Vector3d t = queries.centreline_tangent(station_m);
  return queries.centreline_point(station_m) + lateral_m * Eigen::Vector3d(-t.y(), t.x(), 0.0) +
         height_m * Eigen::Vector3d::UnitZ();
}

}  // namespace flisp::sim::test

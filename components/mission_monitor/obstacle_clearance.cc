#include "components/mission_monitor/obstacle_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "components/sim_world/section_profile.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_queries.h"

namespace flisp::mission {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Sides of the section polygon: chords of a 13 m circle then deviate from it by 0.1 mm.
constexpr int kSectionSides = 720;

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Distance from a point to a vertical cylinder (0 inside).
double cylinder_distance(const Eigen::Vector3d& p, const sim::Cylinder& cylinder) {
  const double radial =
      std::max(0.0, (p.head<2>() - cylinder.base.head<2>()).norm() - cylinder.radius_m);
  const double bottom = cylinder.base.z(), top = bottom + cylinder.height_m;
  const double vertical = std::max({0.0, bottom - p.z(), p.z() - top});
  return std::hypot(radial, vertical);
}

}  // namespace

struct ObstacleClearance::Impl {
  explicit Impl(const sim::World& w)
      : world(w), queries(w), profile(w.section), ring(profile.ring(kSectionSides, {})) {}

  // Distance in the section plane from (l, h) to the wall part of the lining.
  double wall_distance(const Eigen::Vector2d& lh) const {
    if (!profile.inside_lining(lh)) return 0.0;
    const std::vector<Eigen::Vector2d>& points = ring.points;
    double nearest = kInfinity;
    for (std::size_t i = static_cast<std::size_t>(ring.floor_edges); i < points.size(); ++i) {
      nearest = std::min(nearest, segment_distance(lh, points[i], points[(i + 1) % points.size()]));
    }
    return nearest;
  }

  // The gate's material is the slab [s0, s1] times the section minus the
  // opening; the distance to such a product is the hypotenuse of the
  // distances to its two factors.
  double gate_distance(double s, const Eigen::Vector2d& lh, const sim::Gate& gate) const {
    const double along = std::max({0.0, gate.station_m - s, s - (gate.station_m + gate.thickness_m)});
    double across = 0.0;  // inside the material's cross-section
    const double right = gate.opening_lateral_m - 0.5 * gate.opening_width_m;
    const double left = gate.opening_lateral_m + 0.5 * gate.opening_width_m;
    const double lintel = profile.floor_height(0.0) + gate.opening_height_m;
    if (gate.opening_width_m > 0.0 && lh.x() > right && lh.x() < left && lh.y() < lintel) {
      across = std::min({lh.x() - right, left - lh.x(), lintel - lh.y()});
    }
    return std::hypot(along, across);
  }

  sim::World world;
  sim::WorldQueries queries;
  sim::SectionProfile profile;
  sim::SectionProfile::Ring ring;
};

ObstacleClearance::ObstacleClearance(const sim::World& world)
    : impl_(std::make_unique<Impl>(world)) {}
ObstacleClearance::~ObstacleClearance() = default;
ObstacleClearance::ObstacleClearance(ObstacleClearance&&) noexcept = default;
ObstacleClearance& ObstacleClearance::operator=(ObstacleClearance&&) noexcept = default;

Clearances ObstacleClearance::at(const Eigen::Vector3d& point, double t_s) const {
  const sim::TunnelCoordinates at = impl_->queries.locate(point);
  // Height above the invert: the floor centreline point is at the silt depth.
  const double height = point.z() - impl_->queries.centreline_point(at.station_m).z() +
                        impl_->world.section.silt_depth_m;
  const Eigen::Vector2d lh(at.lateral_m, height);
  Clearances result;
  result.station_m = at.station_m;
  result.wall_m = impl_->wall_distance(lh);
  result.gate_m = kInfinity;
  for (const sim::Gate& gate : impl_->world.gates) {
    result.gate_m = std::min(result.gate_m, impl_->gate_distance(at.station_m, lh, gate));
  }
  result.person_m = kInfinity;
  for (const sim::Cylinder& person : sim::people_at(impl_->world, t_s)) {
    result.person_m = std::min(result.person_m, cylinder_distance(point, person));
  }
  return result;
}

}  // namespace flisp::mission

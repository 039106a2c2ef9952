#include "components/sim_world/world_queries.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "components/sim_world/centreline.h"
#include "components/sim_world/person_motion.h"
#include "components/sim_world/section_profile.h"
#include "components/sim_world/world_actors.h"

namespace flisp::sim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A surface near a point: signed distance (negative inside it) and its nearest point.
struct Nearby {
  double distance_m = kInfinity;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::string what;
};

// Signed distance from a point to a vertical cylinder, and its nearest point.
Nearby near_cylinder(const Eigen::Vector3d& p, const Cylinder& cylinder) {
  const Eigen::Vector2d offset = p.head<2>() - cylinder.base.head<2>();
  const double rho = offset.norm();
  const Eigen::Vector2d direction = rho > 1e-12 ? Eigen::Vector2d(offset / rho) : Eigen::Vector2d::UnitX();
  const double bottom = cylinder.base.z(), top = bottom + cylinder.height_m;
  const double radial = rho - cylinder.radius_m;
  const double vertical = std::max(bottom - p.z(), p.z() - top);
  Nearby near;
  if (radial > 0.0 || vertical > 0.0) {
    near.point.head<2>() = cylinder.base.head<2>() + direction * std::min(rho, cylinder.radius_m);
    near.point.z() = std::clamp(p.z(), bottom, top);
    near.distance_m = (p - near.point).norm();
  } else if (radial > vertical) {
    near.point.head<2>() = cylinder.base.head<2>() + direction * cylinder.radius_m;
    near.point.z() = p.z();
    near.distance_m = radial;
  } else {
    near.point = {p.x(), p.y(), p.z() - bottom < top - p.z() ? bottom : top};
    near.distance_m = vertical;
  }
  return near;
}

}  // namespace

struct WorldQueries::Impl {
  explicit Impl(World w)
      : world(std::move(w)), centreline(world.segments, world.slope), profile(world.section) {}

  // Station, lateral offset and height above the invert of a point.
  Eigen::Vector3d section_coordinates(const Eigen::Vector3d& p) const {
    const Centreline::Projection at = centreline.project(p.head<2>());
    return {at.station_m, at.lateral_m, p.z() - world.slope * at.station_m + profile.silt_m()};
  }
  Eigen::Vector3d from_section(double station, double lateral, double height) const {
    return centreline.to_world(station, lateral, height - profile.silt_m());
  }

  Nearby near_lining(const Eigen::Vector3d& slh) const {
    const SectionProfile::Nearest nearest = profile.nearest_boundary(slh.tail<2>());
    return {nearest.distance_m, from_section(slh.x(), nearest.point.x(), nearest.point.y()),
            nearest.on_floor ? "floor" : "wall"};
  }

  // The gate as a slab across the section with the opening cut out, in
  // section coordinates; distances along the tunnel scaled to metres at the
  // point's lateral offset.
  Nearby near_gate(const Eigen::Vector3d& slh, const Gate& gate) const {
    const double s = slh.x(), l = slh.y(), h = slh.z();
    const double s0 = gate.station_m, s1 = gate.station_m + gate.thickness_m;
    const double metres_per_station =
        std::max(1e-3, 1.0 - centreline.curvature(std::clamp(s, s0, s1)) * l);
    const double along = std::max(s0 - s, s - s1) * metres_per_station;
    const double nearest_s = std::clamp(s, s0, s1);

    // Across: signed distance to the gate's material in the section plane.
    const double right = gate.opening_lateral_m - 0.5 * gate.opening_width_m;
    const double left = gate.opening_lateral_m + 0.5 * gate.opening_width_m;
    const double lintel = profile.floor_height(0.0) + gate.opening_height_m;
    double across = -kInfinity;
    Eigen::Vector2d nearest_lh(l, h);
    if (gate.opening_width_m > 0.0) {
      if (l > right && l < left && h < lintel) {
        const double to_right = l - right, to_left = left - l, to_lintel = lintel - h;
        across = std::min({to_right, to_left, to_lintel});
        if (across == to_right) nearest_lh.x() = right;
        else if (across == to_left) nearest_lh.x() = left;
        else nearest_lh.y() = lintel;
      } else {
        const Eigen::Vector2d in_opening(std::clamp(l, right, left), std::min(h, lintel));
        across = -(Eigen::Vector2d(l, h) - in_opening).norm();
        nearest_lh = in_opening;
      }
    }
    Nearby near;
    near.what = "gate " + gate.name;
    if (along > 0.0 && across > 0.0) {
      near.distance_m = std::hypot(along, across);
      near.point = from_section(nearest_s, nearest_lh.x(), nearest_lh.y());
    } else if (along > across) {
      near.distance_m = along;
      const double face = along > 0.0 ? nearest_s : (s - s0 < s1 - s ? s0 : s1);
      near.point = from_section(face, l, h);
    } else {
      near.distance_m = across;
      near.point = from_section(s, nearest_lh.x(), nearest_lh.y());
    }
    return near;
  }

  std::vector<Nearby> nearby(const Eigen::Vector3d& p, double t_s) const {
    const Eigen::Vector3d slh = section_coordinates(p);
    std::vector<Nearby> result{near_lining(slh)};
    for (const Gate& gate : world.gates) result.push_back(near_gate(slh, gate));
    for (const Person& person : world.people) {
      const Eigen::Vector2d at = station_lateral_at(person, t_s);
      const Cylinder cylinder{from_section(at.x(), at.y(), profile.floor_height(at.y())),
                              person.radius_m, person.height_m};
      Nearby near = near_cylinder(p, cylinder);
      near.what = "person " + person.name;
      result.push_back(std::move(near));
    }
    return result;
  }

  World world;
  Centreline centreline;
  SectionProfile profile;
};

WorldQueries::WorldQueries(World world) : impl_(std::make_unique<Impl>(std::move(world))) {}
WorldQueries::~WorldQueries() = default;
WorldQueries::WorldQueries(WorldQueries&&) noexcept = default;
WorldQueries& WorldQueries::operator=(WorldQueries&&) noexcept = default;

const World& WorldQueries::world() const { return impl_->world; }

TunnelCoordinates WorldQueries::locate(const Eigen::Vector3d& point) const {
  const Centreline::Projection at = impl_->centreline.project(point.head<2>());
  return {at.station_m, at.lateral_m, impl_->centreline.heading_rad(at.station_m)};
}

Eigen::Vector3d WorldQueries::centreline_point(double station_m) const {
  return impl_->centreline.to_world(station_m, 0.0, 0.0);
}

Eigen::Vector3d WorldQueries::centreline_tangent(double station_m) const {
  const Eigen::Vector2d t = impl_->centreline.plan_tangent(station_m);
  return {t.x(), t.y(), 0.0};
}

double WorldQueries::axis_height_m() const { return impl_->profile.axis_height_m(); }

Eigen::Vector3d WorldQueries::point_at(double station_m, double lateral_m, double height_m) const {
  return impl_->from_section(station_m, lateral_m,
                             impl_->profile.floor_height(lateral_m) + height_m);
}

FloorContact WorldQueries::floor_under(const Eigen::Vector3d& point) const {
  const Centreline& centreline = impl_->centreline;
  const SectionProfile& profile = impl_->profile;
  const Centreline::Projection at = centreline.project(point.head<2>());
  const double s = at.station_m, l = at.lateral_m;
  FloorContact contact;
  contact.height_m = impl_->from_section(s, l, profile.floor_height(l)).z();
  // The floor as z(u, l) with u the distance along the tunnel at this lateral offset.
  const double metres_per_station = std::max(1e-3, 1.0 - centreline.curvature(s) * l);
  const double rise_along = impl_->world.slope / metres_per_station;
  const double rise_across = profile.floor_slope(l);
  const Eigen::Vector2d t = centreline.plan_tangent(s);
  const Eigen::Vector3d tangent(t.x(), t.y(), 0.0);
  const Eigen::Vector3d left(-t.y(), t.x(), 0.0);
  contact.normal = (Eigen::Vector3d::UnitZ() - rise_along * tangent - rise_across * left).normalized();
  for (const WaterPatch& patch : impl_->world.water) {
    if (s >= patch.station_start_m && s <= patch.station_end_m && l >= patch.lateral_min_m &&
        l <= patch.lateral_max_m) {
      contact.water = true;
      contact.wheel_slip = patch.wheel_slip;
      break;
    }
  }
  return contact;
}

std::optional<Contact> WorldQueries::sphere_contact(const Eigen::Vector3d& centre, double radius_m,
                                                    double t_s) const {
  std::optional<Contact> deepest;
  for (Nearby& near : impl_->nearby(centre, t_s)) {
    const double penetration = radius_m - near.distance_m;
    if (penetration > 0.0 && (!deepest || penetration > deepest->penetration_m)) {
      deepest = Contact{std::move(near.what), near.point, penetration};
    }
  }
  return deepest;
}

double WorldQueries::clearance(const Eigen::Vector3d& point, double t_s) const {
  double nearest = kInfinity;
  for (const Nearby& near : impl_->nearby(point, t_s)) nearest = std::min(nearest, near.distance_m);
  return std::max(0.0, nearest);
}

}  // namespace flisp::sim

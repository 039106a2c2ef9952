#include "components/sim_raycast/dynamic_intersect.h"

#include <cmath>
#include <limits>

namespace flisp::sim {

namespace {

// Intersections are computed in double: a ray 100 m long through a 0.25 m
// person loses the millimetres that a LiDAR resolves in float.
constexpr double kParallel = 1e-12;

// Records a crossing at t with normal n (flipped to face the ray, as the
// incidence angle of a return is measured against the side the ray came from).
bool take(double t, const Eigen::Vector3d& normal, const Eigen::Vector3d& direction, Surface surface,
          float min_m, RayHit& hit) {
  if (!(t >= min_m) || !(t < hit.distance_m)) return false;
  const Eigen::Vector3d facing = normal.dot(direction) > 0.0 ? -normal : normal;
  hit.distance_m = static_cast<float>(t);
  hit.surface = surface;
  hit.normal = facing.normalized().cast<float>();
  return true;
}

}  // namespace

bool intersect_cylinder(const Ray& ray, const Cylinder& cylinder, float min_m, RayHit& hit) {
  const Eigen::Vector3d o = ray.origin.cast<double>();
  const Eigen::Vector3d d = ray.direction.cast<double>();
  const Eigen::Vector3d& b = cylinder.base;
  const double r = cylinder.radius_m;
  const double top = b.z() + cylinder.height_m;
  bool changed = false;

  // Side: |(o + t d - b)_xy| = r, with the crossing's height on the cylinder.
  const double dx = o.x() - b.x();
  const double dy = o.y() - b.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > kParallel) {
    const double half_b = dx * d.x() + dy * d.y();
    const double c = dx * dx + dy * dy - r * r;
    const double discriminant = half_b * half_b - a * c;
    if (discriminant >= 0.0) {
      const double root = std::sqrt(discriminant);
      for (const double t : {(-half_b - root) / a, (-half_b + root) / a}) {
        const double z = o.z() + t * d.z();
        if (z < b.z() || z > top) continue;
        const Eigen::Vector3d normal(dx + t * d.x(), dy + t * d.y(), 0.0);
        changed |= take(t, normal, d, Surface::kPerson, min_m, hit);
      }
    }
  }
  // Caps: the discs at the bottom and the top.
  if (std::abs(d.z()) > kParallel) {
    for (const double z : {b.z(), top}) {
      const double t = (z - o.z()) / d.z();
      const double px = dx + t * d.x();
      const double py = dy + t * d.y();
      if (px * px + py * py > r * r) continue;
      changed |= take(t, Eigen::Vector3d::UnitZ(), d, Surface::kPerson, min_m, hit);
    }
  }
  return changed;
}

bool intersect_box(const Ray& ray, const OrientedBox& box, float min_m, RayHit& hit) {
  // Slabs in the box's own frame.
  const Eigen::Vector3d o = box.rotation.transpose() * (ray.origin.cast<double>() - box.centre);
  const Eigen::Vector3d d = box.rotation.transpose() * ray.direction.cast<double>();
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  int exit_axis = -1;
  for (int i = 0; i < 3; ++i) {
    const double h = box.half_extents[i];
    if (std::abs(d[i]) < kParallel) {
      if (std::abs(o[i]) > h) return false;
      continue;
    }
    double t1 = (-h - o[i]) / d[i];
    double t2 = (h - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_enter) {
      t_enter = t1;
      enter_axis = i;
    }
    if (t2 < t_exit) {
      t_exit = t2;
      exit_axis = i;
    }
  }
  if (t_enter > t_exit || enter_axis < 0) return false;
  // A ray starting inside the box meets its far face (as it would a closed mesh).
  const bool from_outside = t_enter >= min_m;
  const double t = from_outside ? t_enter : t_exit;
  const int axis = from_outside ? enter_axis : exit_axis;
  const Eigen::Vector3d normal = box.rotation.col(axis);
  return take(t, normal, ray.direction.cast<double>(), Surface::kVehicle, min_m, hit);
}

bool intersect_scene(const Ray& ray, const DynamicScene& scene, float min_m, RayHit& hit) {
  bool changed = false;
  for (const Cylinder& person : scene.people) changed |= intersect_cylinder(ray, person, min_m, hit);
  for (const OrientedBox& vehicle : scene.vehicles) changed |= intersect_box(ray, vehicle, min_m, hit);
  return changed;
}

}  // namespace flisp::sim

// Exact ray intersection with the moving bodies of a DynamicScene: vertical
// cylinders (people, with their caps) and oriented boxes (vehicles). They move
// every instant, so rebuilding an Embree scene per scan would cost more than
// testing the handful of bodies analytically per ray.
#pragma once

#include "components/sim_raycast/ray_caster.h"

namespace flisp::sim {

/// Nearest crossing of the cylinder's surface at a distance in [min_m, hit.distance_m);
/// when found, overwrites `hit` (surface kPerson) and returns true.
bool intersect_cylinder(const Ray& ray, const Cylinder& cylinder, float min_m, RayHit& hit);

/// The same for a box (surface kVehicle).
bool intersect_box(const Ray& ray, const OrientedBox& box, float min_m, RayHit& hit);

/// Every body of the scene, nearest first wins; returns true when `hit` changed.
bool intersect_scene(const Ray& ray, const DynamicScene& scene, float min_m, RayHit& hit);

}  // namespace flisp::sim

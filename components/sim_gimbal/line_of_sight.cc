#include "components/sim_gimbal/line_of_sight.h"

#include <vector>

namespace flisp::sim {

bool line_of_sight(const RayCaster& caster, const DynamicScene& scene, const Eigen::Vector3d& from,
                   const Eigen::Vector3d& to, double margin_m) {
  const Eigen::Vector3d span = to - from;
  const double length = span.norm();
  if (length <= margin_m) return true;
  std::vector<Ray> ray(1);
  ray[0].origin = from.cast<float>();
  ray[0].direction = (span / length).cast<float>();
  std::vector<RayHit> hit;
  caster.cast(ray, 0.0f, static_cast<float>(length - margin_m), scene, hit);
  return hit[0].surface == Surface::kNone;
}

}  // namespace flisp::sim

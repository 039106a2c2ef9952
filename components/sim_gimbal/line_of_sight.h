// Whether the camera sees the UAV: one ray from the camera to the marker,
// against the tunnel and the people (not the UAV itself). The whole UAV is
// drawn or none of it; partial occlusion (the edge of a gate opening cutting
// the marker) is not modelled.
#pragma once

#include <Eigen/Core>

#include "components/sim_raycast/ray_caster.h"

namespace flisp::sim {

/// True when nothing of `caster` or `scene` lies on the segment from `from` to
/// `to`, short of `to` by more than `margin_m`.
bool line_of_sight(const RayCaster& caster, const DynamicScene& scene, const Eigen::Vector3d& from,
                   const Eigen::Vector3d& to, double margin_m = 0.05);

}  // namespace flisp::sim

#include "components/uav_planner/initial_path.h"

namespace flisp::uav {

Eigen::Vector3d project_into_sphere(const Eigen::Vector3d& desired, const Eigen::Vector3d& lowest,
                                    double radius_m) {
  const Eigen::Vector3d offset = desired - lowest;
  const double distance = offset.norm();
  if (distance <= radius_m) return desired;
  return lowest + radius_m * offset / distance;
}

void initial_path(const ReferencePaths& reference, double comm_radius_m,
                  std::vector<Eigen::Vector3d>& out) {
  out.clear();
  for (const ReferencePoint& p : reference.points) {
    out.push_back(project_into_sphere(p.desired, p.lowest, comm_radius_m));
  }
}

}  // namespace flisp::uav

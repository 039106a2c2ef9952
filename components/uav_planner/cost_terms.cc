#include "components/uav_planner/cost_terms.h"

#include <algorithm>

namespace flisp::uav {

double point_segment_distance(const Eigen::Vector3d& e, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length_sq = ab.squaredNorm();
  if (length_sq <= 0.0) return (e - a).norm();
  const double t = std::clamp((e - a).dot(ab) / length_sq, 0.0, 1.0);
  return (a + t * ab - e).norm();
}

double safety_cost(double distance_m, double corridor_radius_m) {
  if (distance_m >= corridor_radius_m) return 0.0;
  const double gap = corridor_radius_m - distance_m;
  return gap * gap;
}

double smoothness_cost(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                       const Eigen::Vector3d& end) {
  return point_segment_distance(zeta, start, end);
}

double progress_reward(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                       const Eigen::Vector3d& end) {
  const double span = (start - end).norm();
  if (span <= 0.0) return 0.0;
  return (span - (zeta - end).norm()) / span;
}

double height_cost(const Eigen::Vector3d& zeta, const Eigen::Vector3d& start,
                   const Eigen::Vector3d& up) {
  const double dz = (zeta - start).dot(up);
  return dz * dz;
}

NeighbourTerms::NeighbourTerms(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                               const Eigen::Vector3d& up)
    : start_(start), end_(end), up_(up), start_to_end_(end - start),
      length_sq_(start_to_end_.squaredNorm()), span_((start - end).norm()) {}

double NeighbourTerms::smoothness(const Eigen::Vector3d& zeta) const {
  // point_segment_distance(zeta, start, end) with ab and its squared length reused.
  if (length_sq_ <= 0.0) return (zeta - start_).norm();
  const double t = std::clamp((zeta - start_).dot(start_to_end_) / length_sq_, 0.0, 1.0);
  return (start_ + t * start_to_end_ - zeta).norm();
}

double NeighbourTerms::progress(const Eigen::Vector3d& zeta) const {
  if (span_ <= 0.0) return 0.0;
  return (span_ - (zeta - end_).norm()) / span_;
}

double NeighbourTerms::height(const Eigen::Vector3d& zeta) const { return height_cost(zeta, start_, up_); }

double total_cost(const CostTerms& terms, const OptimizerParams& weights) {
  return weights.alpha * terms.safety + weights.beta * terms.smoothness -
         weights.eta * terms.progress + weights.delta * terms.height;
}

}  // namespace flisp::uav

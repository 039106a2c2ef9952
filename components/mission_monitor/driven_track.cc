#include "components/mission_monitor/driven_track.h"

#include "components/path_metrics/path_metrics.h"

namespace flisp::mission {

DrivenTrack::DrivenTrack(double spacing_m) : spacing_m_(spacing_m) {}

void DrivenTrack::add(const Eigen::Vector3d& position) {
  newest_ = position;
  if (kept_.empty() || (position - kept_.back()).norm() >= spacing_m_) kept_.push_back(position);
}

std::vector<Eigen::Vector3d> DrivenTrack::points() const {
  std::vector<Eigen::Vector3d> points = kept_;
  if (!points.empty() && points.back() != newest_) points.push_back(newest_);
  return points;
}

double DrivenTrack::length_m() const { return metrics::path_length(points()); }
double DrivenTrack::smoothness_rad() const { return metrics::path_smoothness(points()); }
double DrivenTrack::tortuosity() const { return metrics::path_tortuosity(points()); }

}  // namespace flisp::mission

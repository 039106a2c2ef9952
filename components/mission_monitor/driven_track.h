// A vehicle's driven track from its ground-truth positions, one point per
// `spacing_m` of travel, and the paper's smoothness S and tortuosity τ of it
// (section VI-A, components/path_metrics). Keeping points by distance makes S
// independent of the ground-truth rate and of the time spent standing still.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::mission {

class DrivenTrack {
 public:
  /// `spacing_m` > 0.
  explicit DrivenTrack(double spacing_m);
  void add(const Eigen::Vector3d& position);

  /// The kept points, then the newest position if it was not kept.
  std::vector<Eigen::Vector3d> points() const;
  double length_m() const;
  double smoothness_rad() const;  ///< S of points()
  double tortuosity() const;      ///< τ of points(); NaN when it ends where it started

 private:
  double spacing_m_;
  std::vector<Eigen::Vector3d> kept_;
  Eigen::Vector3d newest_ = Eigen::Vector3d::Zero();
};

}  // namespace flisp::mission

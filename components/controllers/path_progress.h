// Progress along a path, measured horizontally: the arc length of a point's
// projection on the path's polyline in the xy plane. The UAV follower uses it
// to compare where its reference and the UGV are along the UAV path (the
// paper pairs each UAV waypoint with a UGV waypoint, eq. 25), so heights and
// vertical legs (a gate dive) do not count as progress.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::control {

class PathProgress {
 public:
  /// The polyline through `path`'s points, their heights ignored; points
  /// horizontally on top of the previous one add nothing.
  explicit PathProgress(const std::vector<Eigen::Vector3d>& path);

  /// At least one horizontal segment: progress can be measured.
  bool usable() const { return vertices_.size() >= 2; }
  /// Horizontal length of the polyline [m].
  double length_m() const { return arc_.empty() ? 0.0 : arc_.back(); }

  /// Arc length [m] from the path's start to the point of the polyline
  /// nearest to `point` (horizontally). The first and last segments are
  /// extended: a point before the start has a negative arc length, one past
  /// the end more than length_m(), so how far behind or ahead it is still
  /// counts. 0 when not usable().
  double arc_length_of(const Eigen::Vector3d& point) const;

  /// Heading [rad, from x towards y] of the polyline's segment at arc length
  /// `arc_m` (the first or last segment beyond the ends). 0 when not usable().
  double heading_at(double arc_m) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<double> arc_;  ///< arc length at each vertex
};

}  // namespace flisp::control

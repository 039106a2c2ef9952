// Replanning from the commanded state: the part of a new path that lies ahead
// of the position commanded now, so that the new trajectory starts there (with
// the commanded velocity and acceleration) instead of jumping to the path's
// first pose.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::trajectory {

/// The waypoints of `path` beyond the projection of `from` on the polyline,
/// without those closer than `min_gap_m` to `from` (a very short first segment
/// would need a violent start), except the path's end, which is kept unless
/// reached (within 1 cm) or passed. Empty when nothing is left ahead.
std::vector<Eigen::Vector3d> path_ahead(const std::vector<Eigen::Vector3d>& path,
                                        const Eigen::Vector3d& from, double min_gap_m);

}  // namespace flisp::trajectory

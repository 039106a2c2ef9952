// The inputs of eq. (25): the UGV path resampled, the minimum safe altitude path
// P_lowest and the desired altitude path P_h derived from it (paper IV-B,
// "Initial Path Planning").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/uav_planner/uav_planner_params.h"

namespace flisp::uav {

/// One sample of the UGV path with what the UAV stages need there.
struct ReferencePoint {
  Eigen::Vector3d floor;    ///< the UGV path point (on the floor), LiDAR frame
  Eigen::Vector3d lowest;   ///< p_i^l of eq. (25): floor + lowest_height_m * up
  Eigen::Vector3d desired;  ///< p_i^h of eq. (25): floor + desired_height_m * up
  Eigen::Vector3d tangent;  ///< unit direction of travel, perpendicular to up
  Eigen::Vector3d lateral;  ///< up x tangent: unit, to the left of travel
  double station_m;         ///< distance along the UGV path from its first point
};

struct ReferencePaths {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< unit, against gravity
  std::vector<ReferencePoint> points;
};

/// "" when `ugv_path` (at least two finite points, not all in one place along the
/// horizontal) and `up` (finite, non-zero) are usable, else what is wrong.
std::string check_ugv_path(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up);

/// Resamples `ugv_path` every reference.waypoint_spacing_m along its polyline (the
/// first and last point kept) and lifts each sample along `up` (normalised here)
/// to P_lowest and, until desired_from_centreline() moves it, P_h (the UGV path
/// lifted to the desired altitude). Precondition: check_ugv_path() returned "".
void build_reference_paths(const std::vector<Eigen::Vector3d>& ugv_path,
                           const Eigen::Vector3d& up, const ReferenceParams& params,
                           ReferencePaths& out);

/// "" when `centreline` (the tunnel centreline on the floor, LiDAR frame) can give
/// P_h: at least two finite points, not all in one place along the horizontal;
/// else what is wrong, e.g. "the centreline has 1 points; P_h needs at least 2".
std::string check_centreline(const std::vector<Eigen::Vector3d>& centreline,
                             const Eigen::Vector3d& up);

/// Paper IV-B: "a desired altitude path, P_h, is projected from the tunnel
/// centerline". For each reference point, P_h becomes the centreline point in its
/// cross-section (the vertical plane through its floor point, across its
/// tangent; the crossing nearest it when there are several) lifted by
/// desired_height_m along up, so that p_i^h and p_i^l of eq. (25) lie in one
/// cross-section. Past the centreline's ends its end segment is extended, when it
/// runs within 60 degrees of the tangent; a point whose plane it does not cross
/// keeps P_h from the UGV path. Returns how many points took P_h from the
/// centreline. Preconditions: check_centreline() returned "", and `reference`
/// comes from build_reference_paths().
std::size_t desired_from_centreline(const std::vector<Eigen::Vector3d>& centreline,
                                    const ReferenceParams& params, ReferencePaths& reference);

}  // namespace flisp::uav

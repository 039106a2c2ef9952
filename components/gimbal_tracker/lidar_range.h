// The UAV's position from the short-range LiDAR: the points near where the
// tracker expects the UAV (a sphere around the prediction, or a cylinder
// along a camera bearing when only the bearing is known) are split into
// Euclidean clusters (PCL), and the cluster of UAV-like size nearest the
// expectation is the UAV. The LiDAR sees only the near side of the body, so
// the cluster's centroid lies nearer than the body's centre: it is moved
// back along the line of sight by `centre_depth_m`. A UAV flies in free
// space: a cluster with other points of the scan within `isolation_m` of it
// is a piece of something larger (sparse returns from a wall split into
// small clusters at range) and is rejected; so is a UAV that close to a wall.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace flisp::tracker {

struct LidarRangeParams {
  double cluster_tolerance_m = 0.15;  ///< largest gap inside one cluster
  int min_points = 3;
  double max_extent_m = 0.8;     ///< clusters larger than this are not the UAV (walls, people)
  /// From the centroid of the visible points to the body's centre along the
  /// line of sight; about half the body's depth as seen from behind and below.
  double centre_depth_m = 0.2;
  double isolation_m = 0.4;
  /// Points of the scan within isolation_m of a cluster that still leave it
  /// isolated (noise, spray); more: rejected.
  int max_neighbours = 2;
};

/// Points of one scan in the UGV's base_link, and the sensor's origin there.
struct LidarScan {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector3f> points;
};

struct LidarFix {
  Eigen::Vector3d position;  ///< body centre estimate in base_link [m]
  Eigen::Vector3d centroid;  ///< of the cluster's points
  int points = 0;
  double extent_m = 0.0;  ///< largest distance of a point from the centroid
};

/// The UAV within `radius_m` of `predicted`.
std::optional<LidarFix> find_uav_near(const LidarScan& scan, const LidarRangeParams& params,
                                      const Eigen::Vector3d& predicted, double radius_m);

/// The UAV within `radius_m` of the ray from `ray_origin` along the unit
/// `direction`, between `min_range_m` and `max_range_m` along it: the nearest
/// such cluster to the ray's origin (what the camera saw is in front).
std::optional<LidarFix> find_uav_along(const LidarScan& scan, const LidarRangeParams& params,
                                       const Eigen::Vector3d& ray_origin,
                                       const Eigen::Vector3d& direction, double radius_m,
                                       double min_range_m, double max_range_m);

}  // namespace flisp::tracker

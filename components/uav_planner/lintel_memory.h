// A short memory of sluice-gate lintels for the "dive and recovery" (paper VI,
// "Sluice Gate Traversal"), our deviation from the paper's per-scan planner
// (docs/uav_planner.md, "Deviations"). The UGV's OS1-64 sits 1.1 m above the
// floor with a vertical field of view of +-16.6 deg, so a lintel h above the
// floor leaves its view once the UGV is closer than (h - 1.1) / tan(16.6 deg):
// 8 m for a 3.5 m lintel, 11 m for 4.5 m. A planner that looks at the current
// scan only stops diving there, and the UAV climbs back into the lintel it was
// diving under.
//
// The memory keeps the lintel points the gate stage found (UavPlan::
// lintel_points_m) in the UGV's odometry frame, one per voxel (the lowest, so
// that the dive's depth is not lost to the thinning), and hands them back in a
// later frame's LiDAR frame (UavPlanner::plan()'s remembered_lintel) until they
// are more than forget_behind_m behind the LiDAR (the gate's back and the
// recovery after it are covered) or older than max_age_s (odometry drifts). At
// most max_points are kept (the oldest go first), so the memory stays small
// however long the mission. Plain data, no framework: uav/flisp_planner feeds it
// the UGV odometry at each cloud's stamp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flisp::uav {

struct LintelMemoryParams {
  /// Points are thinned to one per cube of this edge, in the odometry frame.
  double voxel_m = 0.2;
  /// A point farther than this behind the LiDAR (against its forward axis, level)
  /// is forgotten: the gate is passed and the UAV has recovered.
  double forget_behind_m = 5.0;
  /// A point last seen longer ago than this is forgotten (odometry drift; a UGV
  /// waiting before a gate keeps its lintel this long).
  double max_age_s = 60.0;
  /// Points kept at most; beyond it the oldest are forgotten.
  std::size_t max_points = 2048;

  /// "" or the first problem, "lintel_memory.<field> = <value> is outside ...".
  std::string validate() const;
};

class LintelMemory {
 public:
  /// Throws std::invalid_argument with LintelMemoryParams::validate()'s message.
  explicit LintelMemory(const LintelMemoryParams& params);

  /// Forgets the points behind the LiDAR at `odom_from_lidar` or too old at
  /// `time_s` (also those stamped more than max_age_s after it: the clock went
  /// back), and returns the rest in that LiDAR frame (valid until the next call).
  const std::vector<Eigen::Vector3f>& recall(const Eigen::Isometry3d& odom_from_lidar, double time_s);

  /// Keeps `lidar_points` (LiDAR frame at `odom_from_lidar`, seen at `time_s`):
  /// a point whose voxel is already held refreshes its time and keeps the lower
  /// of the two; then the oldest go while more than max_points are held.
  /// Non-finite points are ignored.
  void remember(const std::vector<Eigen::Vector3f>& lidar_points,
                const Eigen::Isometry3d& odom_from_lidar, double time_s);

  std::size_t size() const { return voxels_.size(); }
  void clear() { voxels_.clear(); }

 private:
  struct Kept {
    Eigen::Vector3d odom;  ///< the lowest point seen in the voxel, odometry frame
    double time_s;         ///< when a point of the voxel was last seen
  };

  void forget_oldest_beyond_bound();

  LintelMemoryParams params_;
  // By voxel key (x, then y, then z index): recall() hands the points back in
  // that order, neighbours together, as the obstacle search's chunks want them
  // (segment_neighbours.h).
  std::map<std::uint64_t, Kept> voxels_;
  std::vector<Eigen::Vector3f> recalled_;
};

}  // namespace flisp::uav

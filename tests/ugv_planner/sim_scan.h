// Simulated OS1-64 sweeps of the shipped world files (components/sim_lidar, the
// closed loop's sensor) for the UGV planner's tests: a vehicle on the floor at a
// station, lateral offset and heading, rolled with the curved invert under it.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::ugv::test {

struct SimPose {
  double station_m = 10.0;
  double lateral_m = 0.0;    ///< + left of the centreline
  double heading_rad = 0.0;  ///< against the centreline's direction, + left
  double time_s = 0.0;       ///< where the world's walking people are
};

struct SimScan {
  msg::PointCloud cloud;  ///< organized 64 x 1024, LiDAR frame
  Eigen::Isometry3d world_from_lidar = Eigen::Isometry3d::Identity();
  Eigen::Vector3d specific_force_mps2 = Eigen::Vector3d::Zero();  ///< at rest, LiDAR frame
  CloudView view() const;
};

class SimWorldScanner {
 public:
  /// `world_file` relative to $FLISP_SOURCE_DIR (e.g. "config/worlds/left_turn.yaml").
  explicit SimWorldScanner(const std::string& world_file);
  ~SimWorldScanner();

  SimScan scan(const SimPose& pose) const;
  /// Lateral offset from the true centreline of a world point.
  double lateral_of(const Eigen::Vector3d& world) const;
  double station_of(const Eigen::Vector3d& world) const;
  double end_station_m() const;
  /// The upstream face's station of the world's gate `name`; throws if it has none.
  double gate_station_m(const std::string& name) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flisp::ugv::test

// Realistic frames for the UAV planner's tests and benchmark: one simulated
// OS1-64 sweep (components/sim_lidar) of a world file from a pose on the floor
// centreline, and the UGV planner's path on it (components/ugv_planner).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/ugv_planner.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::uav::test {

/// One world loaded with its mesh and ray caster, to scan from many stations.
class SimWorld {
 public:
  /// `world_file`: absolute, or relative to $FLISP_SOURCE_DIR (e.g.
  /// "config/worlds/sluice_gate.yaml"). Throws when the file cannot be read.
  explicit SimWorld(const std::string& world_file);
  ~SimWorld();
  SimWorld(SimWorld&&) noexcept;

  struct Frame {
    msg::PointCloud cloud;  ///< organized 64 x 1024, LiDAR frame, NaN where no return
    ugv::UgvPlan ugv;       ///< the UGV planner on it, level (specific force +z)
    Eigen::Isometry3d world_from_lidar = Eigen::Isometry3d::Identity();
    double floor_z_in_lidar_m = 0.0;  ///< the floor under the LiDAR, in its frame
    ugv::CloudView view() const;      ///< a view of `cloud` (valid while the frame lives)
  };

  /// The sweep from `station_m` on the floor centreline; heading 0 faces growing
  /// stations, pi faces back. `seed` varies the sensor noise.
  Frame scan(double station_m, double heading_rad, unsigned seed = 1) const;

  /// The world's UGV start (station, heading).
  double start_station_m() const;
  double start_heading_rad() const;
  double end_station_m() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// $FLISP_SOURCE_DIR + "/" + relative (or relative as given when it is absolute).
std::string source_path(const std::string& relative);

}  // namespace flisp::uav::test

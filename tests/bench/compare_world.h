// One simulated world for `flisp bench compare` (docs/benchmarks.md): OS1-64
// sweeps (components/sim_lidar) from ground-truth vehicle poses, and a planned
// path measured against the world's geometry (the true centreline, people,
// gates, where the floor turns into wall). The planners never see the truth:
// it only places the sensor (localization from the simulator, so SLAM drift is
// not part of the comparison) and scores the paths afterwards.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::bench {

/// Where the vehicle stands for one frame, in tunnel coordinates (docs/worlds.md).
struct FramePose {
  double station_m = 0.0;
  double lateral_m = 0.0;    ///< + left of the centreline
  double heading_rad = 0.0;  ///< relative to the centreline's tangent: 0 forwards, pi back
  double time_s = 0.0;       ///< simulation time: where walking people are
  unsigned seed = 1;         ///< the sensor noise
};

struct SimFrame {
  msg::PointCloud cloud;  ///< organized 64 x 1024, LiDAR frame, NaN where no return
  Eigen::Isometry3d world_from_lidar = Eigen::Isometry3d::Identity();
  double time_s = 0.0;
  ugv::CloudView view() const;  ///< valid while the frame lives
};

/// A path scored against the world (plan view; the path's points resampled
/// every `kTruthStepM` along it so a two-point path is scored along its length).
struct PathTruth {
  double lateral_mean_m = 0.0;  ///< mean |offset from the true centreline|
  double lateral_max_m = 0.0;
  /// Smallest distance from the path to a person's cylinder, a gate's solid part
  /// or the lining where the floor ends (30 deg incline, docs/worlds.md); the
  /// vehicle's centre runs on the path, so below the half width it touches.
  double min_clearance_m = 0.0;
  std::string nearest;  ///< "wall", "person <name>", "gate <name>"
};

constexpr double kTruthStepM = 0.2;
/// Half the UGV's 0.8 m width (paper Table II): less clearance is a collision.
constexpr double kUgvHalfWidthM = 0.4;

class CompareWorld {
 public:
  /// Throws std::runtime_error naming the file when it cannot be read.
  explicit CompareWorld(const std::string& world_file);
  ~CompareWorld();
  CompareWorld(CompareWorld&&) noexcept;

  SimFrame scan(const FramePose& pose) const;
  /// `path_lidar` in the frame's LiDAR frame.
  PathTruth measure(const std::vector<Eigen::Vector3d>& path_lidar, const SimFrame& frame) const;

  /// Plan-view outline for plots, world frame: the floor's edges (left then
  /// right, every `step_m` from `from_m` to `to_m`), people and gates at time t.
  struct Outline {
    std::vector<Eigen::Vector2d> floor_left, floor_right, wall_left, wall_right;
    struct Disc { Eigen::Vector2d centre; double radius_m; };
    std::vector<Disc> people;
    std::vector<std::vector<Eigen::Vector2d>> gates;  ///< each gate's solid parts as quads
  };
  Outline outline(double from_m, double to_m, double step_m, double time_s) const;

  double end_station_m() const;
  const std::string& name() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace flisp::bench

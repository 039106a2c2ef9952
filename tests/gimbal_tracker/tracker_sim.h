// A closed loop of the simulator's gimbal rig models (head, camera renderer,
// Mid-70 scanner, rig geometry: flisp_sim_gimbal) and the tracker, without
// DDS, in a straight 8 m tunnel: the UGV drives along it (yawing a little),
// the UAV flies ~10 m ahead of it. 100 Hz head steps, 30 Hz images, 10 Hz
// scans, tracker outputs and head commands at 50 Hz, as the components run.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "components/gimbal_tracker/gimbal_tracker.h"

namespace flisp::tracker::test {

struct SimSample {
  double t_s;
  TrackEstimate estimate;
  Eigen::Vector3d truth;  ///< UAV in the UGV's base_link
  double truth_yaw_rad;
  bool visible;
  double off_axis_rad;    ///< angle between the camera's axis and the UAV
  Measurement image_result = Measurement::kNone;  ///< of the newest image
  Measurement scan_result = Measurement::kNone;   ///< of the newest scan
};

struct SimScenario {
  double duration_s = 20.0;
  double uav_ahead_m = 10.0;
  double uav_height_m = 2.6;
  double lateral_amplitude_m = 0.6;   ///< UAV's sideways weave
  double ugv_speed_mps = 0.8;
  double ugv_yaw_amplitude_rad = 0.08;
  /// Whether the UAV can be seen (camera and LiDAR) at t; default always.
  std::function<bool(double)> visible = [](double) { return true; };
};

class TrackerSim {
 public:
  explicit TrackerSim(const GimbalTrackerParams& params = {});
  ~TrackerSim();

  /// Runs the scenario, a sample at every tracker output.
  std::vector<SimSample> run(const SimScenario& scenario);
  /// Processing time of each image and scan by the tracker [s] (of the last run).
  const std::vector<double>& image_seconds() const { return image_seconds_; }
  const std::vector<double>& scan_seconds() const { return scan_seconds_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<double> image_seconds_;
  std::vector<double> scan_seconds_;
};

/// The q-quantile (0..1) of `values` (nearest rank).
double quantile(std::vector<double> values, double q);

}  // namespace flisp::tracker::test

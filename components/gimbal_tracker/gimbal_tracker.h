// The UGV's gimbal tracker of the UAV, without DDS: camera frames (ArUco
// marker, else a bright blob) and short-range LiDAR scans (a Euclidean
// cluster near the prediction) fused by a Kalman filter into the UAV's
// position in the UGV's base_link with its covariance; the marker's pose
// gives the UAV's yaw. The track's state machine says whether the estimate
// may be used, and a PID drives the head to keep the UAV in view (a search
// sweep when there is no track). The paper's "gimbal-mounted tracking suite
// (LiDAR and RGB camera)" that "monitors the UAV's relative position"
// (/work/shared/paper/flisp-paper.tex, system overview and hardware).
//
// Measurements must come in stamp order (the component orders them); one
// older than the last processed is dropped and counted.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/gimbal_tracker/blob_detector.h"
#include "components/gimbal_tracker/camera_intrinsics.h"
#include "components/gimbal_tracker/gimbal_pid.h"
#include "components/gimbal_tracker/lidar_range.h"
#include "components/gimbal_tracker/marker_detector.h"
#include "components/gimbal_tracker/marker_placement.h"
#include "components/gimbal_tracker/mono_image.h"
#include "components/gimbal_tracker/rig_calibration.h"
#include "components/gimbal_tracker/search_pattern.h"
#include "components/gimbal_tracker/track_state_machine.h"
#include "components/gimbal_tracker/uav_kalman_filter.h"
#include "components/gimbal_tracker/yaw_filter.h"

namespace flisp::tracker {

struct GimbalTrackerParams {
  RigCalibration rig;
  CameraIntrinsics camera;
  MarkerDetectorParams marker;
  MarkerPlacement placement;
  BlobDetectorParams blob;
  LidarRangeParams lidar;
  KalmanParams kalman;
  YawFilterParams yaw;
  TrackStateParams track;
  AxisPidParams pan_pid;
  AxisPidParams tilt_pid{4.0, 0.5, 0.0, 1.5, 0.2, 0.002};
  SearchParams search;
  double marker_pixel_sigma = 0.5;    ///< marker centre [px]
  double marker_range_sigma_px = 1.0; ///< error of the marker's side [px], for PnP's range
  double marker_yaw_sigma_rad = 0.15;
  double marker_min_side_for_yaw_px = 20.0;  ///< smaller markers' yaw is not used
  double blob_pixel_sigma = 1.5;      ///< plate centroid [px]
  double lidar_sigma_m = 0.06;        ///< of a cluster's body-centre estimate, each axis
  double lidar_ray_radius_m = 0.5;    ///< acquisition along a blob's bearing
  /// The LiDAR's search sphere grows with the prediction's uncertainty up to
  /// this: beyond, a coasting track would take walls and people for the UAV.
  double lidar_max_search_radius_m = 1.5;
  double lidar_min_range_m = 1.0;
  double lidar_max_range_m = 40.0;
  double gate_sigmas = 3.0;           ///< search windows around the prediction
};

struct TrackEstimate {
  TrackState state = TrackState::kSearching;
  std::string reason;                  ///< why not tracking ("" when tracking)
  bool has_estimate = false;           ///< position etc. valid (tracking or coasting)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< UAV in base_link [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< relative to the UGV, base_link axes [m/s]
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d velocity_covariance = Eigen::Matrix3d::Zero();
  double yaw_rad = 0.0;                ///< UAV heading in base_link
  double yaw_variance = 0.0;
  double time_since_fix_s = 0.0;       ///< infinity before the first fix
};

/// What one frame or scan gave (for tests, logs and benchmarks).
enum class Measurement { kNone, kMarker, kBlob, kLidar, kGatedOut, kDropped };
const char* to_string(Measurement m);

class GimbalTracker {
 public:
  /// Throws std::invalid_argument for an unknown dictionary or marker id.
  explicit GimbalTracker(const GimbalTrackerParams& params);
  ~GimbalTracker();
  GimbalTracker(const GimbalTracker&) = delete;
  GimbalTracker& operator=(const GimbalTracker&) = delete;

  /// The UGV's yaw rate [rad/s], from its odometry; used from the next step on.
  void set_ugv_yaw_rate(double yaw_rate) { ugv_yaw_rate_ = yaw_rate; }
  /// The UAV's own yaw rate [rad/s] from its autopilot (MAVLink ATTITUDE), for
  /// the yaw between marker fixes; 0 when not known (the UAV assumed to hold
  /// its heading). Used from the next step on.
  void set_uav_yaw_rate(double yaw_rate) { uav_yaw_rate_ = yaw_rate; }

  /// A camera frame taken at t_s with the head at pan/tilt [rad].
  Measurement add_image(double t_s, const MonoImageView& image, double pan_rad, double tilt_rad);
  /// A LiDAR scan at t_s, points in the sensor's frame, head at pan/tilt.
  Measurement add_scan(double t_s, const std::vector<Eigen::Vector3f>& points_in_livox,
                       double pan_rad, double tilt_rad);

  /// Advances the track's state to t_s (coasting, lost) and returns the
  /// estimate predicted to t_s.
  TrackEstimate update(double t_s);

  /// Rate command for the head at pan/tilt at t_s, dt_s after the previous.
  GimbalRates gimbal_command(double t_s, double pan_rad, double tilt_rad, double dt_s);

  uint64_t dropped() const { return dropped_; }

 private:
  void advance_to(double t_s);
  void fix(double t_s, bool from_camera);
  // Marker centre minus body centre in base_link, for a UAV in direction `towards`.
  Eigen::Vector3d marker_offset(const Eigen::Vector3d& towards) const;
  Eigen::Matrix3d marker_offset_covariance(const Eigen::Vector3d& towards) const;
  double offset_yaw(const Eigen::Vector3d& towards) const;
  double lateral_sigma() const;           // largest position std. dev. of the filter
  Measurement use_marker(double t_s, const MarkerObservation& o,
                         const Eigen::Isometry3d& base_from_camera);

  GimbalTrackerParams params_;
  std::unique_ptr<MarkerDetector> marker_detector_;
  UavKalmanFilter filter_;
  YawFilter yaw_;
  TrackStateMachine state_;
  GimbalPid pid_;
  bool pid_following_ = false;  // the PID's last target: a track (else the search)
  double ugv_yaw_rate_ = 0.0;
  double uav_yaw_rate_ = 0.0;
  std::optional<double> filter_time_s_;
  double last_measurement_s_ = -1e300;
  uint64_t dropped_ = 0;
  // A blob seen without a track: the LiDAR may find the UAV along its ray.
  struct Ray {
    double t_s;
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;
  };
  std::optional<Ray> acquisition_ray_;
  PointingAngles search_centre_;
  std::optional<double> search_start_s_;
};

}  // namespace flisp::tracker

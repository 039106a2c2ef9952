// What the monitor's page shows (docs/components/monitor_web.md, "The page"):
// the latest of each vehicle topic, kept as plain values, and the alarms
// derived from them, written as the JSON of GET /api/state and /api/cloud.
// Thread-safe: the component's handlers write, the web server's thread reads.
// Two clocks: `clock_s` is the deployment's clock (simulated time in
// simulation: stamps are compared with it for clock skew), `steady_s` a
// monotonic wall clock (how long a health stream has been silent).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "flisp/msg/detections.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/gimbal.h"
#include "flisp/msg/health.h"
#include "flisp/msg/path.h"
#include "flisp/msg/planner_status.h"
#include "flisp/msg/point_cloud.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/uav_track.h"
#include "flisp/msg/velocity.h"

namespace flisp::monitor_web {

enum class Vehicle { kUgv, kUav };

struct AlarmLimits {
  double link_timeout_s = 3.0;  ///< a host's health silent this long: link lost
  double clock_skew_s = 0.5;    ///< |health stamp - receive time| beyond this: clock skew
  std::vector<std::string> hosts;  ///< hosts whose link is watched (e.g. "ugv", "uav")
};

class MonitorState {
 public:
  explicit MonitorState(AlarmLimits limits) : limits_(std::move(limits)) {}

  /// A path in another (named) frame than the UGV pose's, the planners' LiDAR
  /// frame, is placed with the latest UGV pose, as the cloud is.
  void set_path(Vehicle vehicle, const msg::Path& path);
  /// The latest detections of the planner on `vehicle` (each replaces that
  /// planner's earlier ones), placed as paths are.
  void set_detections(Vehicle vehicle, const msg::Detections& detections);
  /// The pose, and the driven trajectory (a point each 0.1 m moved, the last 4000).
  void set_pose(Vehicle vehicle, const msg::Odometry& odometry);
  void set_planner_status(const msg::PlannerStatus& status);
  void set_gimbal(const msg::GimbalState& gimbal);
  void set_track(const msg::UavTrack& track);
  void set_uav_setpoint(const msg::VelocitySetpoint& setpoint);
  void set_progress(const msg::TunnelProgress& progress);
  void set_health(const msg::ComponentHealth& health, double clock_s, double steady_s);
  /// Keeps at most `budget` finite points (select_points), in the world frame:
  /// a cloud in another frame than the UGV pose's is placed with the latest
  /// UGV pose (its mount offset on the vehicle is not known here). Throws
  /// std::invalid_argument for an inconsistent cloud.
  void set_cloud(const msg::PointCloud& cloud, std::size_t budget);

  std::string state_json(double clock_s, double steady_s) const;
  /// {"frame","points":[x,y,z,...]} with centimetre precision.
  std::string cloud_json() const;

  struct Alarm {
    std::string kind;  ///< planner, track_lost, uav_hold, link_lost, clock_skew, component_failed, component_silent
    std::string text;
  };
  std::vector<Alarm> alarms(double steady_s) const;

 private:
  struct Pose {
    double x = 0, y = 0, z = 0, yaw = 0;
  };
  struct VehicleState {
    bool has_pose = false;
    Pose pose;
    std::string frame;
    std::vector<std::array<double, 3>> path;
    std::deque<std::array<double, 2>> trajectory;
  };
  struct ComponentEntry {
    msg::ComponentHealth health;
    double received_steady = 0;
    double skew_s = 0;
    std::map<std::string, double> rates;  // per port "in:topic"/"out:topic" [Hz]
  };
  struct Shown {  // a detection in the world frame
    std::string kind, label;
    double x = 0, y = 0, z = 0, yaw = 0, length = 0, width = 0, height = 0, confidence = 0;
  };
  VehicleState& vehicle(Vehicle v) { return v == Vehicle::kUgv ? ugv_ : uav_; }
  // Under mutex_: (x, y, z) and yaw in `frame`, in the world frame.
  void place_locked(const std::string& frame, double& x, double& y, double& z, double& yaw) const;
  std::vector<Alarm> alarms_locked(double steady_s) const;

  AlarmLimits limits_;
  mutable std::mutex mutex_;
  VehicleState ugv_, uav_;
  bool has_planner_ = false;
  msg::PlannerStatus planner_;
  std::deque<double> planner_latency_s_;  // the last 200 cycles' total_duration
  bool has_gimbal_ = false;
  msg::GimbalState gimbal_;
  bool has_track_ = false;
  msg::UavTrack track_;
  bool has_setpoint_ = false;
  bool uav_hold_ = false;
  std::string uav_hold_reason_;
  bool has_progress_ = false;
  msg::TunnelProgress progress_;
  std::map<std::string, ComponentEntry> components_;  // by host/process/component
  std::map<std::string, double> host_seen_steady_;
  std::vector<Shown> ugv_detections_, uav_detections_;
  std::string cloud_frame_;
  std::vector<float> cloud_xyz_;
};

}  // namespace flisp::monitor_web

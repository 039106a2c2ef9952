// Everything the mission monitor learns about a simulated mission, fed one
// message at a time by the component (which converts them; nothing here knows
// DDS) and read by the progress line and the summary.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "components/mission_monitor/collision_log.h"
#include "components/mission_monitor/cpu_shares.h"
#include "components/mission_monitor/cruise_speed.h"
#include "components/mission_monitor/driven_track.h"
#include "components/mission_monitor/hold_record.h"
#include "components/mission_monitor/obstacle_clearance.h"
#include "components/mission_monitor/planned_paths.h"
#include "components/mission_monitor/planner_cycles.h"
#include "components/mission_monitor/pose_pairing.h"
#include "components/mission_monitor/sample_stats.h"
#include "components/mission_monitor/vehicle.h"
#include "components/sim_world/world.h"

namespace flisp::mission {

struct RecordParams {
  double track_spacing_m = 0.5;  ///< driven tracks keep a point per this much travel
  /// The communication sphere: centred this far above the UGV (P_lowest of the
  /// UAV planner, eq. 25), with this radius.
  double comm_height_m = 3.5;
  double comm_radius_m = 2.5;
  double cruise_settle_s = 5.0;  ///< see CruiseSpeed
  /// The UGV's clearance is measured this far above its base_link (on the
  /// floor): the middle of its 1.0 m body. The UAV's at its centre.
  double ugv_reference_height_m = 0.5;
  std::size_t listed = 10;  ///< collisions and hold episodes listed in full
};

/// The smallest clearance seen, and when and where (the vehicle's own station).
struct ClosestApproach {
  double distance_m = std::numeric_limits<double>::infinity();
  double t_s = std::numeric_limits<double>::quiet_NaN();
  double station_m = std::numeric_limits<double>::quiet_NaN();
  void offer(double distance, double t, double station);
};

struct VehicleClearance {
  ClosestApproach wall;
  ClosestApproach gate;
  ClosestApproach person;
};

class MissionRecord {
 public:
  MissionRecord(const RecordParams& params, const sim::World& world);

  // ---- inputs, in simulated time t [s], world frame
  /// The UGV's station along the tunnel.
  void progress(double station_m);
  void ugv_pose(double t_s, const Eigen::Vector3d& position, double speed_mps);
  /// The UGV's tilt: the angle between its up axis and the vertical [rad]
  /// (eq. 18's theta_max bounds it on the curved floor).
  void ugv_tilt(double tilt_rad) { ugv_tilt_.add(tilt_rad); }
  void uav_pose(double t_s, const Eigen::Vector3d& position);
  void planner_status(Vehicle vehicle, CycleState state, double latency_s,
                      const std::string& reason);
  void planned_path(Vehicle vehicle, const std::vector<Eigen::Vector3d>& path);
  /// A trajectory follower's setpoint (hold or not).
  void setpoint(Vehicle vehicle, double t_s, bool hold, const std::string& reason);
  void collision(const CollisionEvent& event);
  void health(const std::string& process, const std::string& component, double cpu_fraction);

  // ---- what was learnt
  const RecordParams& params() const { return params_; }
  double first_station_m() const { return first_station_m_; }
  double station_m() const { return station_m_; }
  PlannerCycles& planner(Vehicle v) { return planners_[index(v)]; }
  const PlannerCycles& planner(Vehicle v) const { return planners_[index(v)]; }
  const PlannedPaths& planned_paths(Vehicle v) const { return paths_[index(v)]; }
  const DrivenTrack& track(Vehicle v) const { return tracks_[index(v)]; }
  const VehicleClearance& clearance(Vehicle v) const { return clearances_[index(v)]; }
  const HoldRecord& holds(Vehicle v) const { return holds_[index(v)]; }
  const CollisionLog& collisions() const { return collisions_; }
  const CpuShares& cpu() const { return cpu_; }
  const CruiseSpeed& cruise() const { return cruise_; }
  const RunningStats& ugv_tilt() const { return ugv_tilt_; }
  /// UAV-UGV distance at each UAV pose, against the UGV's at the same time or
  /// the newest before it (PosePairing) [m].
  const RunningStats& separation() const { return separation_; }
  double current_separation_m() const { return current_separation_m_; }
  /// Simulated time with both poses known, and the part of it with the UAV
  /// outside the communication sphere [s]; the farthest it was from the centre.
  double comm_observed_s() const { return comm_observed_s_; }
  double comm_outside_s() const { return comm_outside_s_; }
  double comm_max_distance_m() const { return comm_max_distance_m_; }
  bool uav_outside_comm() const { return uav_outside_; }

 private:
  static std::size_t index(Vehicle v) { return static_cast<std::size_t>(v); }
  void offer_clearance(Vehicle v, const Eigen::Vector3d& point, double t_s);
  void measure(const PosePairing::Pair& pair);

  RecordParams params_;
  ObstacleClearance obstacles_;
  bool has_progress_ = false;
  double first_station_m_ = std::numeric_limits<double>::quiet_NaN();
  double station_m_ = std::numeric_limits<double>::quiet_NaN();
  std::array<PlannerCycles, 2> planners_;
  std::array<PlannedPaths, 2> paths_;
  std::array<DrivenTrack, 2> tracks_;
  std::array<VehicleClearance, 2> clearances_;
  std::array<HoldRecord, 2> holds_;
  CollisionLog collisions_;
  CpuShares cpu_;
  CruiseSpeed cruise_;
  RunningStats ugv_tilt_;
  RunningStats separation_;
  PosePairing pairing_;
  double current_separation_m_ = std::numeric_limits<double>::quiet_NaN();
  bool has_uav_sample_ = false;  // a UAV pose measured against the UGV's
  double last_uav_t_s_ = 0.0;
  bool uav_outside_ = false;
  double comm_observed_s_ = 0.0;
  double comm_outside_s_ = 0.0;
  double comm_max_distance_m_ = 0.0;
};

}  // namespace flisp::mission

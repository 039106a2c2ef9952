#include "components/mission_monitor/mission_record.h"

#include <algorithm>

namespace flisp::mission {

void ClosestApproach::offer(double distance, double t, double station) {
  if (distance < distance_m) {
    distance_m = distance;
    t_s = t;
    station_m = station;
  }
}

MissionRecord::MissionRecord(const RecordParams& params, const sim::World& world)
    : params_(params),
      obstacles_(world),
      tracks_{DrivenTrack(params.track_spacing_m), DrivenTrack(params.track_spacing_m)},
      holds_{HoldRecord(params.listed), HoldRecord(params.listed)},
      collisions_(params.listed),
      cruise_(params.cruise_settle_s) {}

void MissionRecord::progress(double station_m) {
  if (!has_progress_) first_station_m_ = station_m;
  has_progress_ = true;
  station_m_ = station_m;
}

void MissionRecord::offer_clearance(Vehicle v, const Eigen::Vector3d& point, double t_s) {
  const Clearances c = obstacles_.at(point, t_s);
  VehicleClearance& record = clearances_[index(v)];
  record.wall.offer(c.wall_m, t_s, c.station_m);
  record.gate.offer(c.gate_m, t_s, c.station_m);
  record.person.offer(c.person_m, t_s, c.station_m);
}

void MissionRecord::ugv_pose(double t_s, const Eigen::Vector3d& position, double speed_mps) {
  tracks_[index(Vehicle::kUgv)].add(position);
  cruise_.speed(t_s, speed_mps);
  offer_clearance(Vehicle::kUgv,
                  position + Eigen::Vector3d(0.0, 0.0, params_.ugv_reference_height_m), t_s);
  for (const PosePairing::Pair& pair : pairing_.ugv(t_s, position)) measure(pair);
}

void MissionRecord::uav_pose(double t_s, const Eigen::Vector3d& position) {
  tracks_[index(Vehicle::kUav)].add(position);
  offer_clearance(Vehicle::kUav, position, t_s);
  for (const PosePairing::Pair& pair : pairing_.uav(t_s, position)) measure(pair);
}

void MissionRecord::measure(const PosePairing::Pair& pair) {
  current_separation_m_ = (pair.uav - pair.ugv).norm();
  separation_.add(current_separation_m_);
  const double from_centre =
      (pair.uav - pair.ugv - Eigen::Vector3d(0.0, 0.0, params_.comm_height_m)).norm();
  if (has_uav_sample_) {  // the interval since the last sample counts as that sample was
    comm_observed_s_ += pair.t_s - last_uav_t_s_;
    if (uav_outside_) comm_outside_s_ += pair.t_s - last_uav_t_s_;
  }
  has_uav_sample_ = true;
  last_uav_t_s_ = pair.t_s;
  uav_outside_ = from_centre > params_.comm_radius_m;
  comm_max_distance_m_ = std::max(comm_max_distance_m_, from_centre);
}

void MissionRecord::planner_status(Vehicle vehicle, CycleState state, double latency_s,
                                   const std::string& reason) {
  planners_[index(vehicle)].add(state, latency_s, reason);
}

void MissionRecord::planned_path(Vehicle vehicle, const std::vector<Eigen::Vector3d>& path) {
  paths_[index(vehicle)].add(path);
}

void MissionRecord::setpoint(Vehicle vehicle, double t_s, bool hold, const std::string& reason) {
  holds_[index(vehicle)].add(t_s, hold, reason);
  if (vehicle == Vehicle::kUgv) cruise_.command(t_s, hold);
}

void MissionRecord::collision(const CollisionEvent& event) { collisions_.add(event); }

void MissionRecord::health(const std::string& process, const std::string& component,
                           double cpu_fraction) {
  cpu_.add(process, component, cpu_fraction);
}

}  // namespace flisp::mission

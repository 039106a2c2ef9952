#include "components/mission_monitor/component/monitor_params.h"

#include "components/uav_planner/uav_planner_params.h"

namespace flisp::mission {

MonitorParams::MonitorParams() {
  // The sphere the UAV planner keeps the UAV in (eq. 25): around P_lowest.
  const uav::ReferenceParams uav_reference;
  record.comm_radius_m = uav_reference.comm_radius_m;
  record.comm_height_m = uav_reference.lowest_height_m;
}

void MonitorParams::declare(core::ParameterDeclaration& d) {
  d.field("world", world, "world file the simulator runs (docs/worlds.md)").non_empty();
  d.field("summary.path", summary_path,
          "JSON file the summary is written to at the end; empty: none");
  d.field("summary.listed", summary_listed,
          "collisions and hold episodes the summary lists in full")
      .range(0, 1000);
  d.field("end.margin_m", end.margin_m,
          "the mission is over when the UGV's station is this far from the world's end [m]")
      .range(0.0, 1e5);
  d.field("end.max_duration_s", end.max_duration_s,
          "end the mission (exit 81) after this much simulated time [s]; 0: no limit")
      .range(0.0, 1e8);
  d.field("end.stall_timeout_s", end.stall_timeout_s,
          "end the mission (exit 82) when the UGV made no progress for this long [s]")
      .range(1.0, 1e8);
  d.field("end.stall_distance_m", end.stall_distance_m,
          "what counts as progress along the tunnel for end.stall_timeout_s [m]")
      .range(0.01, 1000.0);
  d.field("comm_sphere.radius_m", record.comm_radius_m,
          "communication sphere radius (the UAV planner's reference.comm_radius_m) [m]")
      .range(0.1, 1000.0);
  d.field("comm_sphere.height_m", record.comm_height_m,
          "its centre above the UGV (the UAV planner's reference.lowest_height_m) [m]")
      .range(0.0, 1000.0);
  d.field("track.spacing_m", record.track_spacing_m,
          "driven tracks keep one ground-truth point per this much travel, for S and tau [m]")
      .range(0.01, 100.0);
  d.field("cruise.settle_s", record.cruise_settle_s,
          "UGV speed counts as cruise once its follower commanded motion this long [s]")
      .range(0.0, 1000.0);
  d.field("clearance.ugv_height_m", record.ugv_reference_height_m,
          "the UGV's clearance is measured from this far above its base_link [m]")
      .range(0.0, 10.0);
  d.field("display.period_s", display_period_s,
          "wall-clock time between progress lines [s]")
      .range(0.1, 3600.0);
}

}  // namespace flisp::mission

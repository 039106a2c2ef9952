#include "components/mavlink_bridge/component/mavlink_bridge_params.h"

namespace flisp::mavlink_bridge {

void MavlinkBridgeComponentParams::declare(core::ParameterDeclaration& d) {
  d.field("link.bind_address", bind_address, "IPv4 address the MAVLink socket binds").non_empty();
  d.field("link.bind_port", bind_port, "UDP port of the MAVLink socket; 0: any free port").range(0, 65535);
  d.field("link.vehicle_address", vehicle_address, "the vehicle's IPv4 address").non_empty();
  d.field("link.vehicle_port", vehicle_port, "the vehicle's UDP port; 0: the source of its first datagram").range(0, 65535);
  d.field("ids.sysid", sysid, "our MAVLink system id (a companion shares the vehicle's)").range(1, 255);
  d.field("ids.compid", compid, "our component id (191: onboard computer)").range(1, 255);
  d.field("ids.vehicle_sysid", vehicle_sysid, "the vehicle's system id").range(1, 255);
  d.field("ids.vehicle_compid", vehicle_compid, "the autopilot's component id").range(1, 255);
  d.field("rate_hz", rate_hz, "setpoints streamed per second (PX4 wants 20-50) [Hz]").range(20.0, 100.0);
  d.field("link_timeout_s", link_timeout_s, "no vehicle HEARTBEAT this long: link lost [s]").range(1.5, 30.0);
  d.field("operator_max_age_s", operator_max_age_s, "operator commands stamped longer ago are ignored [s]")
      .range(0.1, 60.0);
  d.field("vehicle_name", vehicle_name, "operator commands for another target are ignored").non_empty();
  d.field("frames.body", body_frame, "the follower's setpoint frame (FLU, level: yaw only)").non_empty();
  d.field("frames.local", local_frame, "frame id of vehicle_state (PX4's local NED turned to ENU)").non_empty();
  d.field("offboard.auto", sequencer.auto_offboard, "ask for OFFBOARD once the vehicle is heard; false: on ENTER_OFFBOARD");
  d.field("offboard.pre_stream_s", sequencer.pre_stream_s, "setpoints streamed before DO_SET_MODE [s]").range(0.1, 10.0);
  d.field("offboard.command_timeout_s", sequencer.command_timeout_s, "a command without an ACK is sent again after [s]")
      .range(0.1, 10.0);
  d.field("offboard.command_attempts", command_attempts, "sends of a command before giving up").range(1, 20);
  d.field("offboard.confirm_timeout_s", sequencer.confirm_timeout_s,
          "ACK ACCEPTED but no OFFBOARD HEARTBEAT this long: ask again [s]")
      .range(1.0, 30.0);
  d.field("offboard.retry_period_s", sequencer.retry_period_s, "wait before asking again after a refusal [s]")
      .range(0.1, 60.0);
  SafetyParams& s = safety;
  d.field("safety.setpoint_timeout_s", s.setpoint_timeout_s, "the follower's setpoint older than this: hold [s]")
      .range(0.05, 0.45);
  d.field("safety.use_track", s.use_track,
          "declare the track input and hold unless TRACKING; false: no tracker state (uav_pose is still checked)");
  d.field("safety.track_timeout_s", s.track_timeout_s, "track older than this: hold [s]").range(0.05, 5.0);
  d.field("safety.max_time_since_measurement_s", s.max_time_since_measurement_s,
          "track's time_since_measurement above this: hold [s]")
      .range(0.0, 5.0);
  d.field("safety.pose_timeout_s", s.pose_timeout_s, "uav_pose older than this: hold [s]").range(0.05, 5.0);
  d.field("safety.ugv_odometry_timeout_s", s.ugv_odometry_timeout_s, "UGV odometry older than this: hold [s]")
      .range(0.05, 5.0);
  d.field("safety.path_timeout_s", s.path_timeout_s, "UAV path older than this: hold [s]").range(0.1, 10.0);
  d.field("safety.use_cloud", s.use_cloud, "declare the cloud input and keep clearance_m from its points");
  d.field("safety.cloud_timeout_s", s.cloud_timeout_s, "cloud older than this: hold [s]").range(0.05, 5.0);
  d.field("safety.horizon_s", s.horizon_s, "how far ahead a setpoint's motion is predicted [s]").range(0.05, 5.0);
  d.field("safety.sphere_centre_m", sphere_centre_m, "communication sphere centre in UGV base_link (eq. 25) [m]").size(3);
  d.field("safety.sphere_radius_m", s.sphere_radius_m, "communication sphere radius r (eq. 25) [m]").range(0.1, 100.0);
  d.field("safety.bounds_min_m", bounds_min_m, "box the UAV stays in, UGV base_link, lower corner [m]").size(3);
  d.field("safety.bounds_max_m", bounds_max_m, "upper corner [m]").size(3);
  d.field("safety.clearance_m", s.clearance_m, "closest approach to a cloud point [m]").range(0.0, 10.0);
  d.field("safety.cloud_max_range_m", cloud_max_range_m, "cloud points farther from the sphere centre are not kept [m]")
      .range(1.0, 200.0);
  d.field("mount.xyz_m", mount_xyz_m, "the LiDAR's origin in UGV base_link [m]").size(3);
  d.field("mount.rpy_rad", mount_rpy_rad, "the LiDAR frame in UGV base_link, R = Rz Ry Rx [rad]").size(3);
  LimitParams& l = limits;
  d.field("limits.max_horizontal_speed_mps", l.max_horizontal_speed_mps, "[m/s]").range(0.05, 20.0);
  d.field("limits.max_up_speed_mps", l.max_up_speed_mps, "[m/s]").range(0.05, 10.0);
  d.field("limits.max_down_speed_mps", l.max_down_speed_mps, "[m/s]").range(0.05, 10.0);
  d.field("limits.max_yaw_rate_rps", l.max_yaw_rate_rps, "[rad/s]").range(0.01, 10.0);
  d.field("limits.max_horizontal_accel_mps2", l.max_horizontal_accel_mps2, "[m/s^2]").range(0.05, 20.0);
  d.field("limits.max_vertical_accel_mps2", l.max_vertical_accel_mps2, "[m/s^2]").range(0.05, 20.0);
}

std::string MavlinkBridgeComponentParams::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (bounds_min_m.size() == 3 && bounds_max_m.size() == 3 && bounds_min_m[i] >= bounds_max_m[i]) {
      return "safety.bounds_min_m must be below safety.bounds_max_m on every axis";
    }
  }
  if (sysid == vehicle_sysid && compid == vehicle_compid) return "ids.compid must differ from ids.vehicle_compid";
  return "";
}

BridgeParams MavlinkBridgeComponentParams::bridge() const {
  BridgeParams p;
  p.sysid = static_cast<std::uint8_t>(sysid);
  p.compid = static_cast<std::uint8_t>(compid);
  p.vehicle_sysid = static_cast<std::uint8_t>(vehicle_sysid);
  p.vehicle_compid = static_cast<std::uint8_t>(vehicle_compid);
  p.link_timeout_s = link_timeout_s;
  p.sequencer = sequencer;
  p.sequencer.target_system = p.vehicle_sysid;
  p.sequencer.target_component = p.vehicle_compid;
  p.sequencer.command_attempts = command_attempts;
  p.safety = safety;
  p.safety.sphere_centre = {sphere_centre_m[0], sphere_centre_m[1], sphere_centre_m[2]};
  p.safety.bounds_min = {bounds_min_m[0], bounds_min_m[1], bounds_min_m[2]};
  p.safety.bounds_max = {bounds_max_m[0], bounds_max_m[1], bounds_max_m[2]};
  p.limits = limits;
  return p;
}

}  // namespace flisp::mavlink_bridge

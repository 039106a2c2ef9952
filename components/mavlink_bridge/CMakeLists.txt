# The UAV command bridge (docs/components/mavlink_bridge.md): MAVLink over UDP
# (flisp_mavlink_udp, also used by the simulated PX4 in components/sim_px4),
# the offboard sequence, the safety gate, the limits and the link monitor
# (flisp_mavlink_bridge, no DDS), and the component uav/mavlink_bridge.
flisp_library(flisp_mavlink_udp SOURCES mavlink_udp_link.cc LIBS flisp_mavlink)
flisp_library(flisp_mavlink_bridge
  SOURCES offboard_sequencer.cc link_monitor.cc safety_gate.cc setpoint_limiter.cc mavlink_bridge.cc
  LIBS flisp_mavlink Eigen3::Eigen)

flisp_component(flisp_mavlink_bridge_component
  SOURCES component/mavlink_bridge_params.cc component/mavlink_bridge_component.cc
  LIBS flisp_mavlink_bridge flisp_mavlink_udp flisp_point_cloud_utils flisp_msgs)

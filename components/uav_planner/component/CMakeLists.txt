# uav/flisp_planner: the UAV planner library as a component (UGV path + cloud +
# optional tunnel centreline and UGV odometry in, UAV path + status + gate
# detections out);
# centreline_wait.h, lidar_in_odom.h and once_notes.h are header-only.
# docs/components/uav_planner.md.
flisp_component(flisp_uav_planner_component
  SOURCES flisp_uav_planner_component.cc uav_messages.cc gate_detections.cc
  LIBS flisp_uav_planner flisp_uav_planner_config flisp_point_cloud_utils flisp_msgs)

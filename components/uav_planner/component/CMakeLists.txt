# uav/flisp_planner: the UAV planner library as a component (UGV path + cloud in,
# UAV path + status out). docs/components/uav_planner.md.
flisp_component(flisp_uav_planner_component
  SOURCES flisp_uav_planner_component.cc uav_messages.cc
  LIBS flisp_uav_planner flisp_uav_planner_config flisp_point_cloud_utils flisp_msgs)

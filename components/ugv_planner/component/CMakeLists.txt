# ugv/flisp_planner: the UGV planner library as a component (cloud + IMU in,
# path + status + detections out). docs/components/ugv_planner.md.
flisp_component(flisp_ugv_planner_component
  SOURCES flisp_planner_component.cc cloud_adapter.cc plan_messages.cc detection_messages.cc
  LIBS flisp_ugv_planner flisp_ugv_planner_config flisp_point_cloud_utils flisp_msgs)

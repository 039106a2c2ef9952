# One IDL file per domain; see docs/idl.md.
flisp_idl_library(flisp_msgs IDL_FILES
  header.idl geometry.idl point_cloud.idl imu.idl path.idl velocity.idl
  uav_track.idl gimbal.idl image.idl planner_status.idl health.idl log.idl
  clock.idl sim.idl operator.idl uav_bridge.idl detections.idl)

# The UGV's gimbal rig in simulation: a pan/tilt head carrying a camera that
# images the UAV's ArUco marker and a Livox Mid-70-like LiDAR
# (flisp_sim_gimbal, no DDS, OpenCV kept inside its .cc files), and the
# sim/gimbal_rig component around it. docs/components/sim_gimbal.md.
flisp_library(flisp_sim_gimbal
  SOURCES gimbal_model.cc rig_geometry.cc uav_appearance.cc camera_model.cc
    camera_renderer.cc rosette_pattern.cc livox_scan.cc
    line_of_sight.cc
  LIBS Eigen3::Eigen flisp_sim_raycast flisp_aruco_markers)
target_link_libraries(flisp_sim_gimbal PRIVATE opencv_core opencv_imgproc opencv_aruco)

flisp_component(flisp_sim_gimbal_component SOURCES component/gimbal_rig_component.cc
  LIBS flisp_sim_gimbal flisp_sim_world flisp_sim_world_config flisp_point_cloud_utils flisp_msgs)

# The UGV's gimbal tracker of the UAV (docs/components/gimbal_tracker.md):
# flisp_gimbal_tracker, plain libraries without DDS (OpenCV and PCL only
# inside their .cc files), and the tracker/gimbal component around them.
find_package(PCL REQUIRED COMPONENTS common search segmentation)

flisp_library(flisp_gimbal_tracker
  SOURCES rig_calibration.cc camera_intrinsics.cc mono_image.cc
    marker_detector.cc marker_placement.cc blob_detector.cc lidar_range.cc
    uav_kalman_filter.cc yaw_filter.cc gimbal_pid.cc track_state_machine.cc
    search_pattern.cc gimbal_tracker.cc
  LIBS Eigen3::Eigen flisp_aruco_markers)
target_include_directories(flisp_gimbal_tracker SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(flisp_gimbal_tracker PRIVATE opencv_core opencv_imgproc opencv_calib3d
  opencv_aruco ${PCL_LIBRARIES})

flisp_component(flisp_gimbal_tracker_component SOURCES component/gimbal_tracker_component.cc
  LIBS flisp_gimbal_tracker flisp_point_cloud_utils flisp_msgs)

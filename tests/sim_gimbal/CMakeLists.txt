# Tests of the simulated gimbal rig: the head, the frames, the camera's image
# (detected with cv::aruco), the Mid-70's rosette and returns, and the
# sim/gimbal_rig component hosted by the framework (DDS domains 52-54).
flisp_test(sim_gimbal_model_test
  SOURCES gimbal_model_test.cc rig_geometry_test.cc camera_renderer_test.cc livox_scan_test.cc
  LIBS flisp_sim_gimbal flisp_sim_world opencv_core opencv_imgproc opencv_aruco
  LABELS sim TIMEOUT 120)

flisp_test(sim_gimbal_component_test SOURCES gimbal_rig_component_test.cc
  LIBS flisp_runtime flisp_test_support flisp_point_cloud_utils opencv_core opencv_aruco
  LABELS sim TIMEOUT 120)
flisp_link_components(sim_gimbal_component_test)

# The simulated UGV (docs/components/sim_ugv.md). flisp_sim_ugv: the vehicle,
# IMU and wheel-odometry models on a world's floor, no DDS, no framework;
# flisp_sim_ugv_component: the sim/ugv component around them.
flisp_library(flisp_sim_ugv
  SOURCES frame_differentiator.cc body_plane.cc ugv_model.cc imu_model.cc wheel_odometry.cc
    simulated_ugv.cc centreline_ahead.cc start_pose.cc
  LIBS Eigen3::Eigen flisp_sim_world)

flisp_component(flisp_sim_ugv_component
  SOURCES sim_ugv_component.cc sim_ugv_params.cc ugv_messages.cc
  LIBS flisp_sim_ugv flisp_sim_world_config flisp_msgs)

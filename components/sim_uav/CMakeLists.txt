# The simulated UAV: a PX4-offboard-like velocity-controlled quadrotor
# (flisp_sim_uav, no DDS, no framework), the sim/uav component around it and
# sim/uav_tracker, the stand-in for the gimbal tracker. docs/components/sim_uav.md.
flisp_library(flisp_sim_uav SOURCES uav_model.cc uav_start.cc LIBS Eigen3::Eigen flisp_sim_world)

flisp_component(flisp_sim_uav_component
  SOURCES component/uav_component.cc component/uav_tracker_component.cc
  LIBS flisp_sim_uav flisp_sim_world flisp_sim_world_config flisp_msgs)

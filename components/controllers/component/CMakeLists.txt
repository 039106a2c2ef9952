# ugv/trajectory_follower and uav/trajectory_follower: paths in, trajectories
# and velocity setpoints out (docs/components/trajectory_follower.md).
flisp_component(flisp_trajectory_follower_components
  SOURCES follower_messages.cc ugv/ugv_trajectory_follower.cc uav/uav_trajectory_follower.cc
  LIBS flisp_controllers flisp_trajectory flisp_msgs)

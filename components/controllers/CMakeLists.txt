# flisp_controllers: the feed-forward PD outer loops of both vehicles, the
# followers' hold logic, the UGV's braking stop, the UAV's state in odom and the rate that keeps its
# reference level with the UGV (docs/trajectories.md,
# docs/components/trajectory_follower.md); no DDS, no framework. The ugv/ and
# uav/trajectory_follower components are in component/.
flisp_library(flisp_controllers
  SOURCES ugv_pd_controller.cc uav_pd_controller.cc uav_state_in_odom.cc hold_decision.cc
          ugv_stop_ramp.cc
          path_progress.cc progress_sync.cc operator_pause.cc
  LIBS flisp_trajectory Eigen3::Eigen)
add_subdirectory(component)

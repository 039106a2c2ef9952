# Tests of flisp_controllers (components/controllers): closed loops with the
# simulator's vehicle models, saturation, hold, the UAV's state in odom, the
# UAV reference's progress along its path and its rate; and the followers'
# nearest-stamp lookup.
flisp_test(controllers_test
  SOURCES ugv_controller_test.cc uav_controller_test.cc uav_state_in_odom_test.cc
          nearest_stamp_test.cc hold_decision_test.cc path_progress_test.cc progress_sync_test.cc
          ugv_stop_ramp_test.cc
  LIBS flisp_controllers flisp_sim_ugv flisp_sim_uav flisp_core flisp_msgs LABELS controllers TIMEOUT 60)

# The followers in a framework process with sim/ugv, sim/uav and sim/uav_tracker;
# DDS domains 65-68 and 174-178.
flisp_test(trajectory_follower_component_test
  SOURCES follower_component_test.cc
  LIBS flisp_runtime flisp_test_support flisp_controllers LABELS controllers TIMEOUT 600)
flisp_link_components(trajectory_follower_component_test)

# The operator's pause of the UGV follower (operator_pause.h).
flisp_test(operator_pause_test SOURCES operator_pause_test.cc
  LIBS flisp_controllers LABELS controllers TIMEOUT 60)

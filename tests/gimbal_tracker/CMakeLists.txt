# Tests of the gimbal tracker (docs/components/gimbal_tracker.md): its
# libraries one by one, the tracker in a closed loop with the simulator's rig
# models (flisp_sim_gimbal), and the tracker/gimbal component with
# sim/gimbal_rig over DDS (domains 200 and 230).
flisp_library(flisp_gimbal_tracker_test_sim SOURCES tracker_sim.cc
  LIBS flisp_gimbal_tracker flisp_sim_gimbal flisp_sim_world flisp_sim_raycast)

flisp_test(gimbal_tracker_unit_test
  SOURCES kalman_filter_test.cc gimbal_pid_test.cc track_state_machine_test.cc
    detectors_test.cc lidar_range_test.cc geometry_test.cc
  LIBS flisp_gimbal_tracker flisp_sim_gimbal flisp_sim_world flisp_sim_raycast
  LABELS tracker TIMEOUT 120)

flisp_test(gimbal_tracker_accuracy_test SOURCES tracker_accuracy_test.cc
  LIBS flisp_gimbal_tracker_test_sim LABELS tracker TIMEOUT 300)

flisp_test(gimbal_tracker_component_test SOURCES gimbal_tracker_component_test.cc
  LIBS flisp_runtime flisp_test_support LABELS tracker TIMEOUT 120)
flisp_link_components(gimbal_tracker_component_test)

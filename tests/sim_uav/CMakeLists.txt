# Tests of the simulated UAV: the model (components/sim_uav, fake and real
# worlds), the sim/uav component hosted by the framework (DDS domains 50-51) and
# sim/uav_tracker (172).
flisp_test(sim_uav_model_test SOURCES uav_model_test.cc uav_world_test.cc
  LIBS flisp_sim_uav flisp_sim_world LABELS sim TIMEOUT 60)

flisp_test(sim_uav_component_test SOURCES uav_component_test.cc
  LIBS flisp_runtime flisp_test_support LABELS sim TIMEOUT 120)
flisp_link_components(sim_uav_component_test)

# sim/uav_tracker, the gimbal tracker's stand-in, under the lock-step clock (DDS domain 172).
flisp_test(sim_uav_tracker_component_test SOURCES uav_tracker_component_test.cc
  LIBS flisp_runtime flisp_test_support LABELS sim TIMEOUT 120)
flisp_link_components(sim_uav_tracker_component_test)

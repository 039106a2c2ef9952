# The whole simulator as deployed: every sim component together, in lock-step
# across processes, and as `flisp run` + `flisp topic hz`. DDS domains 55-59.
flisp_test(sim_lockstep_determinism_test
  SOURCES lockstep_determinism_test.cc sim_probes.cc
  LIBS flisp_runtime flisp_test_support LABELS sim integration TIMEOUT 300)
flisp_link_components(sim_lockstep_determinism_test)
# Alone it takes 8 s; beside the full suite's heaviest tests on two cores one run
# of its three lock-step processes had not finished its 2 s of simulated time
# after 120 s (2026-12-13 clean-clone run; 3 runs alone passed): it runs alone
# until that stall is understood.
set_tests_properties(sim_lockstep_determinism_test PROPERTIES RUN_SERIAL TRUE)

flisp_test(sim_deployment_test
  SOURCES sim_deployment_test.cc
  LIBS flisp_test_support LABELS sim integration TIMEOUT 300)
add_dependencies(sim_deployment_test flisp)
# It checks `flisp topic hz` against the LiDAR's real-time 10 Hz; beside a full
# build's heaviest tests on two cores the clouds reached the tool in bunches (11.5 Hz
# over its 3 s window), as in integration_two_process_demo_test: it runs alone.
set_tests_properties(sim_deployment_test PROPERTIES RUN_SERIAL TRUE)

flisp_test(sim_every_world_test
  SOURCES every_world_test.cc
  LIBS flisp_uav_sim_frames flisp_sim_world flisp_path_metrics flisp_point_cloud_utils
       flisp_test_support LABELS sim)

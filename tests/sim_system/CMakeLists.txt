# The whole simulator as deployed: every sim component together, in lock-step
# across processes, and as `flisp run` + `flisp topic hz`. DDS domains 55-59.
flisp_test(sim_lockstep_determinism_test
  SOURCES lockstep_determinism_test.cc sim_probes.cc
  LIBS flisp_runtime flisp_test_support LABELS sim integration TIMEOUT 300)
flisp_link_components(sim_lockstep_determinism_test)

flisp_test(sim_deployment_test
  SOURCES sim_deployment_test.cc
  LIBS flisp_test_support LABELS sim integration TIMEOUT 300)
add_dependencies(sim_deployment_test flisp)

flisp_test(sim_every_world_test
  SOURCES every_world_test.cc
  LIBS flisp_uav_sim_frames flisp_sim_world flisp_path_metrics flisp_point_cloud_utils
       flisp_test_support LABELS sim)

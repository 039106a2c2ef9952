# Tests of the simulated UGV (components/sim_ugv): the vehicle, IMU and
# odometry models against analytic floors, and the sim/ugv component hosted by
# the framework (DDS domains 45-49).
flisp_test(sim_ugv_models_test
  SOURCES ugv_model_test.cc imu_model_test.cc wheel_odometry_test.cc world_terrain_test.cc
  LIBS flisp_sim_ugv LABELS sim)

flisp_test(sim_ugv_component_test
  SOURCES sim_ugv_component_test.cc
  LIBS flisp_runtime flisp_test_support LABELS sim TIMEOUT 180)
target_link_libraries(sim_ugv_component_test PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_sim_ugv_component>"
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_sim_clock>")

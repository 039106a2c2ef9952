# Tests of the ray caster (components/sim_raycast) and the simulated OS1-64
# (components/sim_lidar): against analytic answers on meshes built here, and
# the sim/os1_lidar component in a framework process. DDS domains 40-44.
add_library(flisp_sim_lidar_test_meshes STATIC test_meshes.cc)
target_include_directories(flisp_sim_lidar_test_meshes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flisp_sim_lidar_test_meshes PRIVATE ${FLISP_WARNINGS})
target_link_libraries(flisp_sim_lidar_test_meshes PUBLIC Eigen3::Eigen)

flisp_test(sim_raycast_test SOURCES ray_caster_test.cc
  LIBS flisp_sim_raycast flisp_sim_lidar_test_meshes LABELS sim)

flisp_test(sim_lidar_model_test SOURCES os1_model_test.cc os1_packets_test.cc world_scan_test.cc
  LIBS flisp_sim_lidar flisp_sim_lidar_test_meshes flisp_sim_world LABELS sim)

flisp_test(sim_lidar_component_test SOURCES os1_lidar_component_test.cc
  LIBS flisp_runtime LABELS sim TIMEOUT 120)
# Only the component under test, linked whole so that it registers itself.
target_link_libraries(sim_lidar_component_test PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_sim_lidar_component>")

# The `flisp` command: one program, one file per subcommand.
file(GLOB flisp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flisp/*.cc)
add_executable(flisp ${flisp_sources})
target_include_directories(flisp PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(flisp PRIVATE ${FLISP_WARNINGS})
target_link_libraries(flisp PRIVATE flisp_runtime flisp_introspection flisp_supervisor flisp_bench)
# `flisp plan`: PCD frames and the UGV planner with its YAML parameters.
target_link_libraries(flisp PRIVATE flisp_pcd_io flisp_ugv_planner_config flisp_uav_planner_config)
target_link_libraries(flisp PRIVATE flisp_rosbag_import)  # `flisp bag`: ROS 1 bags
target_link_libraries(flisp PRIVATE flisp_uav_sim_frames)
flisp_link_components(flisp)
target_link_libraries(flisp PRIVATE flisp_recording)  # `flisp record`, `flisp info`: MCAP recordings
target_link_libraries(flisp PRIVATE flisp_point_cloud_utils)  # `flisp bench record`: Ouster-layout clouds
target_link_libraries(flisp PRIVATE flisp_security)  # `flisp security init`

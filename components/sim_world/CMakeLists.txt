# The simulator's world (docs/worlds.md): world files, the tunnel's geometry,
# its triangle mesh and the geometric queries of the vehicle models. A plain
# library: no DDS, no framework headers.
file(GLOB sim_world_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_sim_world SOURCES ${sim_world_sources} LIBS Eigen3::Eigen)
target_link_libraries(flisp_sim_world PRIVATE yaml-cpp)
add_subdirectory(config)

# Tests of the simulator's world library (components/sim_world): one executable.
file(GLOB sim_world_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
flisp_test(sim_world_test SOURCES ${sim_world_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_worlds.cc
  LIBS flisp_sim_world LABELS sim TIMEOUT 120)
# For running the executable by hand; ctest sets FLISP_SOURCE_DIR.
target_compile_definitions(sim_world_test PRIVATE FLISP_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

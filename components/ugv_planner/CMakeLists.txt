# FLISP UGV planner as a plain library (no DDS, no framework headers): the
# paper's section IV-A, one concept per file pair. See docs/ugv_planner.md.
# Every .cc here belongs to the library; the component adapter lives in
# components/ugv_planner/component/.
file(GLOB ugv_planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_ugv_planner SOURCES ${ugv_planner_sources} LIBS Eigen3::Eigen)
add_subdirectory(config)
add_subdirectory(component)

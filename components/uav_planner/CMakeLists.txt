# FLISP UAV planner as a plain library (no DDS, no framework headers): the
# paper's section IV-B, one concept per file pair. See docs/uav_planner.md.
# Every .cc here belongs to the library; the component adapter lives in
# components/uav_planner/component/. It reuses the UGV planner's CloudView,
# ParamCheck and stage timer (flisp_ugv_planner, Eigen only).
file(GLOB uav_planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_uav_planner SOURCES ${uav_planner_sources} LIBS flisp_ugv_planner Eigen3::Eigen)
add_subdirectory(config)
add_subdirectory(component)

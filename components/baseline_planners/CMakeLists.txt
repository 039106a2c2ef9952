# The paper's two baseline UGV planners (section VI, Table III) as plain
# libraries (no DDS, no framework), on a shared local obstacle map; their
# components live in component/. docs/baselines.md.
flisp_library(flisp_baseline_local_map
  SOURCES local_map_params.cc obstacle_raster.cc inflation.cc goal_selection.cc
    local_obstacle_map.cc baseline_frame.cc
  LIBS flisp_ugv_planner Eigen3::Eigen)
# Method III: grid A*.
flisp_library(flisp_astar_planner SOURCES grid_astar.cc astar_planner.cc
  LIBS flisp_baseline_local_map flisp_path_metrics)
# Method II: OMPL's Informed RRT* (OMPL only inside the library's .cc files).
flisp_library(flisp_rrt_planner SOURCES rrt_planner.cc informed_ellipse_sampler.cc
  LIBS flisp_baseline_local_map flisp_path_metrics)
target_link_libraries(flisp_rrt_planner PRIVATE ompl::ompl)
add_subdirectory(component)

# ugv/astar_planner and ugv/rrt_planner: the baseline planner libraries behind
# ugv/flisp_planner's ports. docs/components/baseline_planners.md.
#
# The cloud adapter and the path/status helpers are ugv/flisp_planner's, from
# flisp_ugv_planner_component. That is a component library (linked whole into
# every program that loads components), and CMake refuses a library linked both
# whole and plainly, so it is not named here: every program linking this one
# links it whole too (flisp_link_components).
flisp_component(flisp_baseline_planner_components
  SOURCES astar_planner_component.cc rrt_planner_component.cc baseline_messages.cc
    baseline_params_declaration.cc
  LIBS flisp_astar_planner flisp_rrt_planner flisp_msgs)

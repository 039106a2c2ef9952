# The UAV planner's parameters as config (YAML groups, one per stage), for the
# component and the `flisp plan` command. Separate from the planner library so
# that the library itself depends on Eigen only.
flisp_library(flisp_uav_planner_config SOURCES uav_planner_config.cc
  LIBS flisp_uav_planner flisp_core)

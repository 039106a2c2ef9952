# The UGV planner's parameters as config (YAML groups, one per stage), for the
# component and the `flisp plan` command. Separate from the planner library so
# that the library itself depends on Eigen only.
flisp_library(flisp_ugv_planner_config SOURCES ugv_planner_config.cc
  LIBS flisp_ugv_planner flisp_core)

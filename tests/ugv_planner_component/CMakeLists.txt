# Tests of the ugv/flisp_planner component (components/ugv_planner/component):
# hosted by the framework in one process, and in the built `flisp` program.
# DDS domains 120-129.
set(planner_component_test_libs flisp_runtime flisp_test_support flisp_ugv_tunnel_scan
  flisp_point_cloud_utils)

flisp_test(ugv_planner_component_test
  SOURCES planner_component_test.cc plan_messages_test.cc
  LIBS ${planner_component_test_libs} LABELS ugv_planner TIMEOUT 120)
flisp_link_components(ugv_planner_component_test)

flisp_test(ugv_planner_component_processes_test
  SOURCES planner_processes_test.cc
  LIBS ${planner_component_test_libs} LABELS ugv_planner integration TIMEOUT 300)
flisp_link_components(ugv_planner_component_processes_test)
add_dependencies(ugv_planner_component_processes_test flisp)

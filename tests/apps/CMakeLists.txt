# Tests of the `flisp` program's planner commands, run as a child process.
flisp_test(apps_plan_command_test SOURCES plan_command_test.cc
  LIBS flisp_pcd_test_files flisp_ugv_tunnel_scan flisp_test_support LABELS apps TIMEOUT 300)
add_dependencies(apps_plan_command_test flisp)

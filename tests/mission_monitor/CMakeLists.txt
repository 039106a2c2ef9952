# flisp_mission_monitor (components/mission_monitor): its statistics, end
# rule and output on hand-made samples; then mission/monitor ending real
# `flisp run` / `flisp launch` processes (domains 165-167) and watching the
# closed-loop mission (domain 168).
flisp_test(mission_monitor_test
  SOURCES mission_stats_test.cc mission_end_test.cc obstacle_clearance_test.cc
    mission_output_test.cc
  LIBS flisp_mission_monitor LABELS mission)

flisp_test(mission_monitor_end_test
  SOURCES monitor_end_test.cc
  LIBS flisp_core flisp_test_support LABELS mission integration TIMEOUT 600)
add_dependencies(mission_monitor_end_test flisp)

flisp_test(mission_monitor_mission_test
  SOURCES mission_run_test.cc
  LIBS flisp_core flisp_test_support LABELS mission integration sim TIMEOUT 600)
add_dependencies(mission_monitor_mission_test flisp)

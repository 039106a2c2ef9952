# The closed-loop mission as shipped (config/missions/): its one-process and
# multi-process deployment files stay the same mission.
flisp_test(mission_configs_test SOURCES mission_configs_test.cc
  LIBS flisp_core flisp_test_support LABELS mission)

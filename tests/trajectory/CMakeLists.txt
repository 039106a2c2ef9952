# Tests of flisp_trajectory (components/trajectory, docs/trajectories.md).
flisp_test(trajectory_test
  SOURCES quintic_test.cc minimum_jerk_test.cc bspline_test.cc cruise_test.cc replanning_test.cc
  LIBS flisp_trajectory LABELS trajectory TIMEOUT 60)

# flisp_trajectory: time-parametrised references from planned waypoints (paper
# section IV-C; docs/trajectories.md). Eigen only: no DDS, no framework.
flisp_library(flisp_trajectory
  SOURCES trajectory.cc quintic_segment.cc minimum_jerk_trajectory.cc non_uniform_bspline.cc
    bspline_trajectory.cc cruise_trajectory.cc path_ahead.cc
  LIBS Eigen3::Eigen)

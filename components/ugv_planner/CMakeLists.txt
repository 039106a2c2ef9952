# FLISP UGV planner as a plain library (no DDS, no framework headers): the
# paper's section IV-A, one concept per file pair. See docs/ugv_planner.md.
flisp_library(flisp_ugv_planner
  SOURCES
    cloud_view.cc
    stage_timer.cc
    ugv_planner_params.cc
    input_checks.cc
    attitude_estimation.cc
    dynamic_binning.cc
    curvature_fitting.cc
    centreline.cc
    bayesian_outliers.cc
    floor_height.cc
    floor_projection.cc
    obstacle_detection.cc
    ugv_planner.cc
  LIBS Eigen3::Eigen)

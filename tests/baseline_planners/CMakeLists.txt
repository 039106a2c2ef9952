# Tests of the baseline planners (components/baseline_planners), on synthetic
# scans from tests/ugv_planner/tunnel_scan.h. The libraries' tests are one
# executable each, baseline_<name>_test; the components' run hosted by the
# framework (DDS domains 180-189).
foreach(name local_map grid_astar astar_planner rrt_planner)
  flisp_test(baseline_${name}_test SOURCES ${name}_test.cc
    LIBS flisp_astar_planner flisp_rrt_planner flisp_ugv_tunnel_scan flisp_path_metrics
    LABELS baseline_planners TIMEOUT 120)
endforeach()

flisp_test(baseline_components_test SOURCES components_test.cc
  LIBS flisp_runtime flisp_test_support flisp_ugv_tunnel_scan flisp_point_cloud_utils
  LABELS baseline_planners TIMEOUT 120)
flisp_link_components(baseline_components_test)

# Benchmarks, run by `flisp bench ...` (docs/benchmarks.md).
flisp_library(flisp_bench SOURCES bench_machine.cc transport_bench.cc ugv_bench.cc
  LIBS flisp_runtime flisp_point_cloud_utils flisp_ugv_planner flisp_ugv_tunnel_scan)

# Smoke tests: the quick benchmarks complete and print their tables (targets are
# reported, not enforced: CI machines are shared and noisy).
add_test(NAME bench_transport_quick COMMAND flisp bench transport --quick --domain 91)
set_tests_properties(bench_transport_quick PROPERTIES TIMEOUT 120 LABELS bench
  PASS_REGULAR_EXPRESSION "bench transport: complete, 18 table rows")
add_test(NAME bench_ugv_quick COMMAND flisp bench ugv --frames 500)
set_tests_properties(bench_ugv_quick PROPERTIES TIMEOUT 120 LABELS bench
  PASS_REGULAR_EXPRESSION "bench ugv: complete, [0-9]+ stages, 8 scenarios")
add_test(NAME bench_sim_quick COMMAND flisp bench sim --frames 20
  --world ${PROJECT_SOURCE_DIR}/config/worlds/field_site.yaml)
set_tests_properties(bench_sim_quick PROPERTIES TIMEOUT 120 LABELS bench
  PASS_REGULAR_EXPRESSION "bench sim: complete")
add_test(NAME bench_uav_quick COMMAND flisp bench uav --frames 500)
set_tests_properties(bench_uav_quick PROPERTIES TIMEOUT 120 LABELS bench
  ENVIRONMENT "FLISP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  PASS_REGULAR_EXPRESSION "bench uav: complete, 500 cycles, 6 scenarios")
add_test(NAME bench_mission_quick COMMAND flisp bench mission --quick --domain 93)
set_tests_properties(bench_mission_quick PROPERTIES TIMEOUT 300 LABELS "bench;mission"
  ENVIRONMENT "FLISP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  PASS_REGULAR_EXPRESSION "bench mission: complete")
# `flisp bench compare`: FLISP against grid A* and Informed RRT* on the same simulated frames.
flisp_library(flisp_compare_bench SOURCES compare_world.cc compare_scenarios.cc compare_run.cc compare_stats.cc compare_report.cc compare_plots.cc compare_output.cc LIBS flisp_bench flisp_ugv_planner flisp_uav_planner flisp_astar_planner flisp_rrt_planner flisp_path_metrics flisp_sim_lidar flisp_sim_world flisp_point_cloud_utils opencv_core opencv_imgproc opencv_imgcodecs)
target_link_libraries(flisp PRIVATE flisp_compare_bench)
flisp_test(bench_compare_smoke_test SOURCES compare_smoke_test.cc LIBS flisp_test_support flisp_core LABELS bench TIMEOUT 300)

# Framework benchmarks, run by `flisp bench ...` (docs/benchmarks.md).
flisp_library(flisp_bench SOURCES transport_bench.cc LIBS flisp_runtime flisp_point_cloud_utils)

# Smoke test: the quick transport benchmark completes and prints its table
# (targets are reported, not enforced: CI machines are shared and noisy).
add_test(NAME bench_transport_quick COMMAND flisp bench transport --quick --domain 91)
set_tests_properties(bench_transport_quick PROPERTIES TIMEOUT 120 LABELS bench
  PASS_REGULAR_EXPRESSION "bench transport: complete, 18 table rows")

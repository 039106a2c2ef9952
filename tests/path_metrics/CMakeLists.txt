flisp_test(path_metrics_test SOURCES path_metrics_test.cc LIBS flisp_path_metrics LABELS metrics)

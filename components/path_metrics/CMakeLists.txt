# flisp_path_metrics: the paper's path smoothness and tortuosity (section VI-A).
flisp_library(flisp_path_metrics SOURCES path_metrics.cc LIBS Eigen3::Eigen)

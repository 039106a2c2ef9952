# Plain helpers to read and build flisp::msg::PointCloud (no DDS).
flisp_library(flisp_point_cloud_utils SOURCES point_cloud_fields.cc ouster_point_layout.cc
  LIBS flisp_msgs)

# The framework's demo: a synthetic cloud source, a PCD file source (the same
# output, so a deployment swaps one for the other), and a cloud monitor.
flisp_component(flisp_demo_components
  SOURCES synthetic_cloud_source.cc pcd_cloud_source.cc cloud_monitor.cc
  LIBS flisp_point_cloud_utils flisp_pcd_io)

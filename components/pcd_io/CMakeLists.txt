# flisp_pcd_io: PCD files into LiDAR frames for the planner, read with PCL's own
# reader after checks of everything PCL trusts (pcd_frame.h). PCL headers stay in
# pcd_pcl_reader.cc.
file(GLOB pcd_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
flisp_library(flisp_pcd_io SOURCES ${pcd_io_sources} LIBS flisp_ugv_planner ${PCL_LIBRARIES})
target_include_directories(flisp_pcd_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

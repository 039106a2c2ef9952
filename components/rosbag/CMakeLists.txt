# ROS 1 bag 2.0 files (the paper's dataset), two libraries:
#   flisp_rosbag         the reader, topic selection and bag summaries (plain C++,
#                        no generated types): libbz2 and liblz4 for the chunks
#   flisp_rosbag_import  PointCloud2 / Imu into flisp::msg types as CDR, and the
#                        bag as a flisp::recording::MessageSource (bag_source.h)
find_package(BZip2 REQUIRED)
find_path(LZ4_INCLUDE_DIR lz4frame.h REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)

flisp_library(flisp_rosbag SOURCES
  bag_error.cc bag_input.cc bag_record.cc chunk_decompress.cc bag_reader.cc
  ros_types.cc bag_topic_selection.cc bag_summary.cc
  LIBS BZip2::BZip2 ${LZ4_LIBRARY})
target_include_directories(flisp_rosbag SYSTEM PRIVATE ${LZ4_INCLUDE_DIR})

flisp_library(flisp_rosbag_import SOURCES
  ros_message_cursor.cc ros_sensor_msgs.cc cdr_message.cc bag_source.cc
  LIBS flisp_rosbag flisp_core flisp_point_cloud_utils)

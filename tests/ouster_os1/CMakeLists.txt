# Tests of the Ouster OS1-64 driver (components/ouster_os1): the library
# against the simulator's packets and its organized cloud, damaged packet
# streams, IMU packets, pcap captures; the component ouster/os1 end to end over
# loopback UDP from sim/os1_lidar. DDS domains 223-227.
add_library(flisp_ouster_test_support STATIC sim_scans.cc cloud_match.cc)
target_include_directories(flisp_ouster_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flisp_ouster_test_support PRIVATE ${FLISP_WARNINGS})
target_link_libraries(flisp_ouster_test_support PUBLIC flisp_sim_lidar flisp_sim_world flisp_msgs)

flisp_test(ouster_os1_test SOURCES os1_cloud_test.cc frame_assembler_test.cc pcap_test.cc
  LIBS flisp_ouster_os1 flisp_ouster_test_support flisp_test_support LABELS ouster)

flisp_test(ouster_os1_component_test SOURCES ouster_os1_component_test.cc
  LIBS flisp_runtime flisp_ouster_test_support LABELS ouster TIMEOUT 120)
# Only the components under test, linked whole so that they register themselves.
target_link_libraries(ouster_os1_component_test PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_ouster_os1_component>"
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,flisp_sim_lidar_component>")

# The Ouster OS1-64 driver (docs/components/ouster_os1.md): LEGACY lidar and
# IMU packets, sweeps assembled and projected into organized clouds, pcap
# captures, live UDP, without DDS; and the component ouster/os1 that hosts it.
flisp_library(flisp_ouster_os1
  SOURCES legacy_packet.cc imu_packet.cc beam_intrinsics.cc lidar_scan.cc frame_assembler.cc
          os1_cloud.cc pcap_file.cc udp_extractor.cc pcap_replay.cc udp_packet_receiver.cc
  LIBS flisp_point_cloud_utils flisp_msgs flisp_core Threads::Threads)

flisp_component(flisp_ouster_os1_component
  SOURCES component/ouster_os1_params.cc component/ouster_os1_component.cc
  LIBS flisp_ouster_os1)

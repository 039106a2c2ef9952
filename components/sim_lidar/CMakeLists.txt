# The simulated Ouster OS1-64 LiDAR (docs/components/sim_lidar.md): the sensor
# model and its outputs (organized cloud, LEGACY packets) without DDS, and the
# component sim/os1_lidar that hosts it.
flisp_library(flisp_sim_lidar
  SOURCES beam_intrinsics.cc vehicle_motion.cc os1_model.cc os1_cloud.cc os1_packets.cc
          udp_packet_sender.cc
  LIBS flisp_sim_raycast flisp_point_cloud_utils flisp_msgs flisp_core Threads::Threads)

flisp_component(flisp_sim_lidar_component
  SOURCES component/os1_lidar_params.cc component/os1_lidar_component.cc
  LIBS flisp_sim_lidar flisp_sim_world flisp_sim_world_config)

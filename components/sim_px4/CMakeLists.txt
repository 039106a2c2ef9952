# The simulator's PX4 (docs/components/sim_px4.md): PX4's offboard state
# machine behind MAVLink (px4_offboard_emulator, no DDS, no sockets) and the
# component sim/px4 that puts it on a UDP port beside sim/uav.
flisp_library(px4_offboard_emulator SOURCES px4_offboard_emulator.cc LIBS flisp_mavlink)

flisp_component(flisp_sim_px4_component
  SOURCES component/sim_px4_component.cc
  LIBS px4_offboard_emulator flisp_mavlink_udp flisp_msgs Eigen3::Eigen)

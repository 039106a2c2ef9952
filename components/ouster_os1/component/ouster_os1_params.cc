#include "components/ouster_os1/component/ouster_os1_params.h"

namespace flisp::ouster {

void OusterOs1Params::declare(core::ParameterDeclaration& d) {
  d.field("columns", columns, "columns per sweep, the sensor's lidar_mode: 512, 1024 or 2048")
      .range(512, 2048);
  d.field("frame_id", frame_id, "frame of the published cloud (the LiDAR frame)").non_empty();
  d.field("imu_frame_id", imu_frame_id, "frame of the published IMU samples").non_empty();
  d.field("stamp", stamp,
          "cloud and IMU stamps: the packets' own timestamps (sensor), or those shifted so the "
          "newest packet of each frame or sample is stamped when it was received (host)")
      .one_of({"sensor", "host"});
  d.field("udp.bind_address", bind_address, "IPv4 address the UDP sockets bind").non_empty();
  d.field("udp.lidar_port", lidar_port, "UDP port of the lidar packets").range(1, 65535);
  d.field("udp.imu_port", imu_port, "UDP port of the IMU packets (0: none)").range(0, 65535);
  d.field("pcap.file", pcap_file, "a pcap capture replayed instead of live UDP (\"\": live)");
  d.field("pcap.rate", pcap_rate,
          "replay speed: 1 real time, 2 twice as fast, 0 as fast as possible")
      .range(0.0, 1000.0);
  d.field("pcap.shutdown_at_end", pcap_shutdown_at_end,
          "end the process (status 0, or 80 on a malformed capture) once the capture is replayed");
  d.field("beams.altitudes_deg", altitudes_deg,
          "beam altitudes, the unit's beam_intrinsics (default: Gen-1 design) [deg]")
      .range(-90.0, 90.0)
      .size(64);
  d.field("beams.azimuth_offsets_deg", azimuth_offsets_deg,
          "beam azimuth offsets from the encoder angle [deg]")
      .range(-45.0, 45.0)
      .size(64);
  d.field("beams.lidar_origin_to_beam_origin_mm", lidar_origin_to_beam_origin_mm,
          "beam origin offset n of Ouster's XYZ model (firmware 1.x: 0; 2.x OS1: 12.163) [mm]")
      .range(0.0, 100.0);
  d.field("statistics_period_s", statistics_period_s,
          "how often packet and frame statistics are checked and logged [s]")
      .range(0.1, 3600.0);
}

std::string OusterOs1Params::validate() const {
  if (columns != 512 && columns != 1024 && columns != 2048) {
    return "columns " + std::to_string(columns) + " is not one of 512, 1024, 2048";
  }
  if (pcap_file.empty() && imu_port == lidar_port) {
    return "udp.imu_port equals udp.lidar_port (" + std::to_string(lidar_port) + ")";
  }
  if (altitudes_deg.size() != 64 || azimuth_offsets_deg.size() != 64)
    return "";  // reported per field
  const std::string problem = intrinsics().problem();
  return problem.empty() ? "" : "beams: " + problem;
}

BeamIntrinsics OusterOs1Params::intrinsics() const {
  return BeamIntrinsics{altitudes_deg, azimuth_offsets_deg, lidar_origin_to_beam_origin_mm};
}

}  // namespace flisp::ouster

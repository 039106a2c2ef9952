// Parameters of ouster/os1, grouped as in the deployment file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/ouster_os1/beam_intrinsics.h"
#include "core/parameters.h"

namespace flisp::ouster {

struct OusterOs1Params {
  uint32_t columns = 1024;  ///< the sensor's lidar_mode: 512, 1024 or 2048 columns
  std::string frame_id = "os_lidar";
  std::string imu_frame_id = "os_imu";
  std::string stamp =
      "sensor";  ///< "sensor": packet timestamps; "host": shifted to the receive time
  std::string bind_address = "0.0.0.0";
  uint32_t lidar_port = 7502;
  uint32_t imu_port = 7503;  ///< 0: no IMU
  std::string pcap_file;     ///< when set, replayed instead of live UDP
  double pcap_rate = 1.0;    ///< capture time x 1/rate; 0: as fast as possible
  bool pcap_shutdown_at_end = false;
  std::vector<double> altitudes_deg = BeamIntrinsics::os1_64_gen1().altitudes_deg;
  std::vector<double> azimuth_offsets_deg = BeamIntrinsics::os1_64_gen1().azimuth_offsets_deg;
  double lidar_origin_to_beam_origin_mm = 0.0;
  double statistics_period_s = 1.0;

  void declare(core::ParameterDeclaration& d);
  std::string validate() const;
  BeamIntrinsics intrinsics() const;
};

}  // namespace flisp::ouster

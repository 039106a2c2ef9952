// uav/mavlink_bridge's parameters: the link, the ids, the rates, and the
// library's SequencerParams, SafetyParams and LimitParams (docs/components/mavlink_bridge.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/mavlink_bridge/mavlink_bridge.h"
#include "core/parameters.h"

namespace flisp::mavlink_bridge {

struct MavlinkBridgeComponentParams {
  std::string bind_address = "127.0.0.1";
  uint32_t bind_port = 14540;  // where PX4 SITL sends to its onboard companion
  std::string vehicle_address = "127.0.0.1";
  uint32_t vehicle_port = 14580;  // 0: answer the source of the vehicle's first datagram
  uint32_t sysid = 1, compid = 191, vehicle_sysid = 1, vehicle_compid = 1;
  double rate_hz = 20.0;
  double link_timeout_s = 3.0;
  double operator_max_age_s = 2.0;
  std::string vehicle_name = "uav";
  std::string body_frame = "base_link";
  std::string local_frame = "px4_local_enu";
  double cloud_max_range_m = 12.0;
  std::vector<double> mount_xyz_m{0.3, 0.0, 1.1};
  std::vector<double> mount_rpy_rad{0.0, 0.0, 0.0};
  std::vector<double> sphere_centre_m{0.0, 0.0, 3.5};
  std::vector<double> bounds_min_m{-10.0, -6.0, 0.5};
  std::vector<double> bounds_max_m{10.0, 6.0, 8.0};
  uint32_t command_attempts = 3;
  SequencerParams sequencer;
  SafetyParams safety;
  LimitParams limits;

  void declare(core::ParameterDeclaration& d);
  std::string validate() const;
  /// The library's parameters, vectors filled in.
  BridgeParams bridge() const;
};

}  // namespace flisp::mavlink_bridge

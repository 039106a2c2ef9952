// The IMU packet of an Ouster OS1 (formats.md "Ouster OS1-64"): a 48-byte UDP
// datagram to port 7503, little-endian: sys_ts u64 @0, accel_ts u64 @8,
// gyro_ts u64 @16 [ns], acceleration x, y, z f32 [g] @24, @28, @32, angular
// velocity x, y, z f32 [deg/s] @36, @40, @44, in the sensor's IMU frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace flisp::ouster {

constexpr std::size_t kImuPacketBytes = 48;
constexpr double kStandardGravityMps2 = 9.80665;  // 1 g, as Ouster's drivers convert

/// An IMU packet in SI units.
struct ImuSample {
  uint64_t sys_ts_ns = 0;                   ///< when the packet was made
  uint64_t accel_ts_ns = 0;                 ///< when the acceleration was read
  uint64_t gyro_ts_ns = 0;                  ///< when the angular velocity was read
  double acceleration_mps2[3] = {0, 0, 0};  ///< specific force, gravity included
  double angular_velocity_rps[3] = {0, 0, 0};
};

/// The sample, or nothing when `size` is not kImuPacketBytes.
std::optional<ImuSample> parse_imu_packet(const uint8_t* data, std::size_t size);

}  // namespace flisp::ouster

#include "components/ouster_os1/imu_packet.h"

#include <cmath>
#include <cstring>

namespace flisp::ouster {

namespace {
template <class T>
T get(const uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  return value;
}
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

std::optional<ImuSample> parse_imu_packet(const uint8_t* data, std::size_t size) {
  if (size != kImuPacketBytes) return std::nullopt;
  ImuSample sample;
  sample.sys_ts_ns = get<uint64_t>(data + 0);
  sample.accel_ts_ns = get<uint64_t>(data + 8);
  sample.gyro_ts_ns = get<uint64_t>(data + 16);
  for (int i = 0; i < 3; ++i) {
    sample.acceleration_mps2[i] = get<float>(data + 24 + 4 * i) * kStandardGravityMps2;
    sample.angular_velocity_rps[i] = get<float>(data + 36 + 4 * i) * kDegToRad;
  }
  return sample;
}

}  // namespace flisp::ouster

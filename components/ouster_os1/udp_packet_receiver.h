// Live packets: two UDP sockets (lidar, IMU) bound at start(), read by one
// thread with poll(). Not at construction: `flisp check` and `flisp component
// describe` construct components, and must not take the ports of a running
// driver. Socket buffers are asked for 8 MiB: a 2048-column sweep is 1.6 MB
// and the default (~208 kB) overflows whenever the thread is late by a few
// packets (the kernel may grant less: net.core.rmem_max).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "components/ouster_os1/packet_source.h"

namespace flisp::ouster {

class UdpPacketReceiver : public PacketSource {
 public:
  /// Will bind `bind_address` (IPv4 dotted, e.g. 0.0.0.0 or 127.0.0.1) at both
  /// ports; imu_port 0 opens no IMU socket. Throws std::runtime_error when the
  /// address is not IPv4.
  UdpPacketReceiver(const std::string& bind_address, uint16_t lidar_port, uint16_t imu_port);
  ~UdpPacketReceiver() override;
  UdpPacketReceiver(const UdpPacketReceiver&) = delete;
  UdpPacketReceiver& operator=(const UdpPacketReceiver&) = delete;

  /// Binds the sockets and starts the thread; throws std::runtime_error naming
  /// the address and port when a socket cannot be bound (port in use).
  void start(PacketHandlers handlers) override;
  void stop() override;
  /// The receive buffer the kernel granted the lidar socket [bytes].
  int receive_buffer_bytes() const { return receive_buffer_bytes_; }

 private:
  void run(PacketHandlers handlers);

  std::string bind_address_;
  uint16_t lidar_port_;
  uint16_t imu_port_;
  int lidar_socket_ = -1;
  int imu_socket_ = -1;
  int receive_buffer_bytes_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace flisp::ouster

#include "components/ouster_os1/udp_packet_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace flisp::ouster {

namespace {

constexpr int kRequestedBufferBytes = 8 << 20;
constexpr int kPollTimeoutMs = 100;  // how soon stop() is noticed
constexpr int kMaxBatch = 256;

int open_socket(const std::string& address, uint16_t port) {
  const std::string where = address + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1) {
    throw std::runtime_error("bind address '" + address + "' is not an IPv4 address");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("no UDP socket for " + where + ": " + std::strerror(errno));
  int buffer = kRequestedBufferBytes;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot bind UDP " + where + ": " + reason);
  }
  return fd;
}

}  // namespace

UdpPacketReceiver::UdpPacketReceiver(const std::string& bind_address, uint16_t lidar_port,
                                     uint16_t imu_port)
    : bind_address_(bind_address), lidar_port_(lidar_port), imu_port_(imu_port) {
  in_addr parsed{};
  if (::inet_pton(AF_INET, bind_address.c_str(), &parsed) != 1) {
    throw std::runtime_error("bind address '" + bind_address + "' is not an IPv4 address");
  }
}

UdpPacketReceiver::~UdpPacketReceiver() {
  stop();
  if (lidar_socket_ >= 0) ::close(lidar_socket_);
  if (imu_socket_ >= 0) ::close(imu_socket_);
}

void UdpPacketReceiver::start(PacketHandlers handlers) {
  if (lidar_socket_ < 0) lidar_socket_ = open_socket(bind_address_, lidar_port_);
  if (imu_port_ != 0 && imu_socket_ < 0) imu_socket_ = open_socket(bind_address_, imu_port_);
  socklen_t size = sizeof receive_buffer_bytes_;
  ::getsockopt(lidar_socket_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes_, &size);
  stopping_ = false;
  thread_ = std::thread([this, handlers = std::move(handlers)] { run(handlers); });
}

void UdpPacketReceiver::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void UdpPacketReceiver::run(PacketHandlers handlers) {
  // Larger than any UDP payload (65507 bytes): nothing is ever cut.
  std::vector<uint8_t> buffer(65536);
  pollfd fds[2] = {{lidar_socket_, POLLIN, 0}, {imu_socket_, POLLIN, 0}};
  const nfds_t count = imu_socket_ >= 0 ? 2 : 1;
  while (!stopping_) {
    const int ready = ::poll(fds, count, kPollTimeoutMs);
    if (ready < 0 && errno != EINTR) {
      handlers.ended(std::string("poll failed: ") + std::strerror(errno));
      return;
    }
    for (nfds_t i = 0; ready > 0 && i < count; ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      // Drain what is queued (a bounded batch, so stop() and the other socket
      // are not starved by a fast sender).
      for (int batch = 0; batch < kMaxBatch; ++batch) {
        const ssize_t n = ::recv(fds[i].fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
        if (n < 0) break;
        (i == 0 ? handlers.lidar : handlers.imu)(buffer.data(), static_cast<std::size_t>(n));
      }
    }
  }
}

}  // namespace flisp::ouster

#include "components/sim_lidar/udp_packet_sender.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

namespace flisp::sim {

UdpPacketSender::UdpPacketSender(const std::string& host, uint16_t port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int status = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (status != 0 || found == nullptr) {
    throw std::runtime_error("udp.host '" + host + "' does not resolve: " + gai_strerror(status));
  }
  socket_ = ::socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  if (socket_ >= 0) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(found->ai_addr);
    address_.assign(bytes, bytes + found->ai_addrlen);
  }
  freeaddrinfo(found);
  if (socket_ < 0) {
    throw std::runtime_error("udp.host '" + host + "': no UDP socket: " + std::strerror(errno));
  }
  thread_ = std::thread([this] { run(); });
}

UdpPacketSender::~UdpPacketSender() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
  ::close(socket_);
}

void UdpPacketSender::send(std::vector<std::vector<uint8_t>> packets, double duration_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(packets);
    pending_duration_s_ = duration_s;
  }
  wake_.notify_all();
}

uint64_t UdpPacketSender::sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

uint64_t UdpPacketSender::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

void UdpPacketSender::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
    if (stopping_) return;
    std::vector<std::vector<uint8_t>> packets = std::move(pending_);
    pending_.clear();
    const auto spacing = std::chrono::duration<double>(pending_duration_s_ / packets.size());
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < packets.size(); ++i) {
      // Waiting on the condition variable, so stop() need not wait out a sweep.
      if (wake_.wait_until(lock, start + std::chrono::duration_cast<std::chrono::nanoseconds>(spacing * i),
                           [this] { return stopping_; })) {
        return;
      }
      lock.unlock();
      const ssize_t n = ::sendto(socket_, packets[i].data(), packets[i].size(), 0,
                                 reinterpret_cast<const sockaddr*>(address_.data()),
                                 static_cast<socklen_t>(address_.size()));
      lock.lock();
      if (n == static_cast<ssize_t>(packets[i].size())) {
        ++sent_;
      } else {
        ++failed_;
      }
    }
  }
}

}  // namespace flisp::sim

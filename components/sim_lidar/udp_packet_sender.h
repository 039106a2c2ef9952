// Sends a scan's LEGACY packets over UDP spread across the sweep, as the real
// sensor does (one packet every 1.56 ms at 1024x10): 64 packets of 12.6 kB sent
// at once would overrun a receiver's default socket buffer (~208 kB) and the
// driver under test would drop most of them.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flisp::sim {

class UdpPacketSender {
 public:
  /// Throws std::runtime_error naming the host when it does not resolve or no socket opens.
  UdpPacketSender(const std::string& host, uint16_t port);
  ~UdpPacketSender();
  UdpPacketSender(const UdpPacketSender&) = delete;
  UdpPacketSender& operator=(const UdpPacketSender&) = delete;

  /// Queues a scan's packets, sent evenly over `duration_s` from now. A scan
  /// still queued when the next arrives is replaced (the sensor never lags).
  void send(std::vector<std::vector<uint8_t>> packets, double duration_s);
  uint64_t sent() const;
  uint64_t failed() const;  ///< sendto errors (no receiver is no error for UDP)

 private:
  void run();

  int socket_ = -1;
  std::vector<uint8_t> address_;  // sockaddr storage of the destination
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::vector<uint8_t>> pending_;
  double pending_duration_s_ = 0.0;
  bool stopping_ = false;
  uint64_t sent_ = 0;
  uint64_t failed_ = 0;
  std::thread thread_;
};

}  // namespace flisp::sim

// Where the driver's packets come from, behind one interface: live UDP
// sockets (udp_packet_receiver.h) or a capture file replayed (pcap_replay.h).
// A source runs its own thread and hands each datagram to the handlers on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace flisp::ouster {

struct PacketHandlers {
  std::function<void(const uint8_t* data, std::size_t size)> lidar;
  std::function<void(const uint8_t* data, std::size_t size)> imu;
  /// The source ended: "" at the end of a capture, else the error that ended it.
  std::function<void(const std::string& error)> ended;
};

class PacketSource {
 public:
  virtual ~PacketSource() = default;
  /// Starts the thread; the handlers run on it until stop().
  virtual void start(PacketHandlers handlers) = 0;
  /// Stops and joins the thread; no handler runs after it returns.
  virtual void stop() = 0;
};

}  // namespace flisp::ouster

// A MAVLink link over one UDP socket: datagrams in (each ends its frames:
// Parser::finish() after every datagram, a frame never spans two), frames out
// to the peer. The peer is either fixed (the vehicle's address and port) or
// learned from the last datagram received (as PX4 answers whoever talks to it).
// Non-blocking: poll() drains what is queued and returns, so the owner's own
// timer drives it (simulated time included) and no thread is needed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "components/mavlink/mavlink_parser.h"

namespace flisp::mavlink {

struct UdpPeer {
  std::string address;  ///< IPv4 dotted
  std::uint16_t port = 0;
};

struct UdpLinkStats {
  std::uint64_t datagrams_received = 0;
  std::uint64_t datagrams_sent = 0;
  std::uint64_t send_errors = 0;       ///< sendto failed (no route, buffer full): counted, not thrown
  std::uint64_t sends_without_peer = 0;  ///< nothing sent: no peer configured or heard yet
};

class UdpLink {
 public:
  /// Binds `bind_address`:`bind_port` (0: an ephemeral port, see local_port()).
  /// `peer`: where frames go; std::nullopt: to the source of the last datagram.
  /// Throws std::runtime_error naming the address and port when either is not
  /// IPv4 or the port cannot be bound.
  UdpLink(const std::string& bind_address, std::uint16_t bind_port, std::optional<UdpPeer> peer,
          Parser::FrameHandler on_frame);
  ~UdpLink();
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  /// Reads every datagram queued now (at most `max_datagrams`) into the parser.
  /// Returns how many were read.
  std::size_t poll(std::size_t max_datagrams = 1024);
  /// Sends one datagram (one or more frames) to the peer; false when not sent
  /// (counted in stats()).
  bool send(const std::vector<std::uint8_t>& bytes);

  std::uint16_t local_port() const { return local_port_; }
  /// The peer frames go to, if known.
  std::optional<UdpPeer> peer() const;
  const UdpLinkStats& stats() const { return stats_; }
  const ParserStats& parser_stats() const { return parser_.stats(); }

 private:
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  bool fixed_peer_ = false;
  bool have_peer_ = false;
  std::uint32_t peer_ip_ = 0;    // network order
  std::uint16_t peer_port_ = 0;  // network order
  Parser parser_;
  UdpLinkStats stats_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace flisp::mavlink

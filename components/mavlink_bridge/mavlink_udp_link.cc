#include "components/mavlink_bridge/mavlink_udp_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace flisp::mavlink {

namespace {

in_addr parse_ipv4(const std::string& address, const char* what) {
  in_addr parsed{};
  if (::inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
    throw std::runtime_error(std::string(what) + " '" + address + "' is not an IPv4 address");
  }
  return parsed;
}

}  // namespace

UdpLink::UdpLink(const std::string& bind_address, std::uint16_t bind_port, std::optional<UdpPeer> peer,
                 Parser::FrameHandler on_frame)
    : parser_(std::move(on_frame)), buffer_(65536) {  // larger than any UDP payload
  const std::string where = bind_address + ":" + std::to_string(bind_port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(bind_port);
  addr.sin_addr = parse_ipv4(bind_address, "bind address");
  if (peer) {
    peer_ip_ = parse_ipv4(peer->address, "peer address").s_addr;
    if (peer->port == 0) throw std::runtime_error("peer " + peer->address + ": port 0 is no destination");
    peer_port_ = htons(peer->port);
    fixed_peer_ = have_peer_ = true;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw std::runtime_error("no UDP socket for " + where + ": " + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + where + ": " + reason);
  }
  sockaddr_in bound{};
  socklen_t size = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &size);
  local_port_ = ntohs(bound.sin_port);
}

UdpLink::~UdpLink() { ::close(fd_); }

std::size_t UdpLink::poll(std::size_t max_datagrams) {
  std::size_t count = 0;
  while (count < max_datagrams) {
    sockaddr_in from{};
    socklen_t size = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), 0, reinterpret_cast<sockaddr*>(&from), &size);
    if (n < 0) break;  // EAGAIN: nothing more queued (errors from ICMP are nothing to read either)
    ++count;
    ++stats_.datagrams_received;
    if (!fixed_peer_) {
      peer_ip_ = from.sin_addr.s_addr;
      peer_port_ = from.sin_port;
      have_peer_ = true;
    }
    parser_.feed(buffer_.data(), static_cast<std::size_t>(n));
    parser_.finish();
  }
  return count;
}

bool UdpLink::send(const std::vector<std::uint8_t>& bytes) {
  if (!have_peer_) {
    ++stats_.sends_without_peer;
    return false;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = peer_ip_;
  to.sin_port = peer_port_;
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (n != static_cast<ssize_t>(bytes.size())) {
    ++stats_.send_errors;
    return false;
  }
  ++stats_.datagrams_sent;
  return true;
}

std::optional<UdpPeer> UdpLink::peer() const {
  if (!have_peer_) return std::nullopt;
  char text[INET_ADDRSTRLEN] = {};
  in_addr ip{};
  ip.s_addr = peer_ip_;
  ::inet_ntop(AF_INET, &ip, text, sizeof text);
  return UdpPeer{text, ntohs(peer_port_)};
}

}  // namespace flisp::mavlink

#include "tests/monitor_web/test_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <stdexcept>

namespace flisp::monitor_web::test {

TestClient::TestClient(uint16_t port, int receive_buffer_bytes) {
  fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (receive_buffer_bytes > 0) setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    throw std::runtime_error(std::string("connect to 127.0.0.1:") + std::to_string(port) + ": " + std::strerror(errno));
  }
}

TestClient::~TestClient() { ::close(fd_); }

void TestClient::send_bytes(const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error("send failed: " + std::string(std::strerror(errno)));
    sent += static_cast<std::size_t>(n);
  }
}

void TestClient::finish_sending() { shutdown(fd_, SHUT_WR); }

bool TestClient::fill(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return false;
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
  char buffer[65536];
  const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
  if (n <= 0) return false;
  pending_.append(buffer, static_cast<std::size_t>(n));
  return true;
}

HttpReply TestClient::read_http(std::chrono::milliseconds timeout, bool head_request) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t end;
  while ((end = pending_.find("\r\n\r\n")) == std::string::npos) {
    if (!fill(deadline)) throw std::runtime_error("no complete HTTP response; got: " + pending_);
  }
  HttpReply reply;
  reply.head = pending_.substr(0, end + 2);
  reply.status = std::stoi(reply.head.substr(9, 3));
  std::size_t length = 0;
  const auto at = reply.head.find("Content-Length: ");
  if (at != std::string::npos && !head_request) length = std::stoul(reply.head.substr(at + 16));
  while (pending_.size() < end + 4 + length) {
    if (!fill(deadline)) throw std::runtime_error("HTTP body cut short");
  }
  reply.body = pending_.substr(end + 4, length);
  pending_.erase(0, end + 4 + length);
  return reply;
}

HttpReply TestClient::get(const std::string& path) {
  send_bytes("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  return read_http();
}

bool TestClient::closed_by_server(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buffer[65536];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n <= 0) return true;
  }
}

HttpReply TestClient::upgrade(const std::string& subprotocol) {
  send_bytes("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
             "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
             "Sec-WebSocket-Protocol: " + subprotocol + "\r\n\r\n");
  HttpReply reply = read_http();
  REQUIRE(reply.status == 101);
  return reply;
}

void TestClient::send_frame(WsOpcode opcode, const std::string& payload, bool fin) {
  send_bytes(encode_frame(opcode, payload, fin, std::array<uint8_t, 4>{0x37, 0xfa, 0x21, 0x3d}));
}

WsMessage TestClient::read_message(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!messages_.empty()) {
      WsMessage m = std::move(messages_.front());
      messages_.erase(messages_.begin());
      return m;
    }
    if (!pending_.empty()) {
      std::string bytes;
      bytes.swap(pending_);
      if (!reader_.feed(bytes, messages_)) throw std::runtime_error("bad frame from the server: " + reader_.error());
      continue;
    }
    if (!fill(deadline)) throw std::runtime_error("no WebSocket message in time");
  }
}

std::string TestClient::read_text(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return "";
    try {
      WsMessage m = read_message(left);
      if (m.opcode == WsOpcode::kText) return m.payload;
    } catch (const std::runtime_error&) {
      return "";
    }
  }
}

}  // namespace flisp::monitor_web::test

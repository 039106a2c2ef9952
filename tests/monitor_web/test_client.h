// A blocking loopback client for the monitor's server tests: raw bytes, HTTP
// requests, and a WebSocket client (masked frames out, server frames read
// with the library's WebSocketReader). Every wait has a timeout.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "components/monitor_web/websocket_reader.h"

namespace flisp::monitor_web::test {

struct HttpReply {
  int status = 0;
  std::string head;  ///< status line and header fields
  std::string body;
};

class TestClient {
 public:
  explicit TestClient(uint16_t port, int receive_buffer_bytes = 0);
  ~TestClient();
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;

  void send_bytes(const std::string& bytes);
  /// Shuts down the sending side (the server reads end of stream).
  void finish_sending();
  /// Reads one HTTP response (its Content-Length body, none for a HEAD request).
  HttpReply read_http(std::chrono::milliseconds timeout = std::chrono::seconds(5), bool head_request = false);
  HttpReply get(const std::string& path);
  /// True when the server closed the connection within the timeout.
  bool closed_by_server(std::chrono::milliseconds timeout = std::chrono::seconds(5));

  /// The opening handshake; returns the 101 response (REQUIREs it).
  HttpReply upgrade(const std::string& subprotocol);
  void send_frame(WsOpcode opcode, const std::string& payload, bool fin = true);
  /// The next message from the server (text, binary, ping, pong or close).
  WsMessage read_message(std::chrono::milliseconds timeout = std::chrono::seconds(5));
  /// The next text message, skipping others; "" on timeout.
  std::string read_text(std::chrono::milliseconds timeout = std::chrono::seconds(5));

 private:
  // Reads more bytes into pending_; false on timeout or EOF.
  bool fill(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  std::string pending_;
  WebSocketReader reader_{WebSocketReader::Limits{64u << 20, false}};
  std::vector<WsMessage> messages_;
};

}  // namespace flisp::monitor_web::test

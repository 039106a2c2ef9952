// Reads a WebSocket byte stream (RFC 6455 section 5) into messages: masked
// frames unmasked, fragments joined, control frames (ping, pong, close)
// handed over between fragments, with limits. The first violation ends the
// stream with the close code the RFC asks for (1002 protocol error, 1007 text
// that is not UTF-8, 1009 message too big); nothing after it is read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "components/monitor_web/websocket_frame.h"

namespace flisp::monitor_web {

struct WsMessage {
  WsOpcode opcode = WsOpcode::kText;  ///< kText, kBinary, kPing, kPong or kClose
  std::string payload;                ///< for kClose: the reason
  uint16_t close_code = 0;            ///< kClose: the code sent, 1005 when none was
};

class WebSocketReader {
 public:
  struct Limits {
    std::size_t max_message_bytes = 1 << 20;  ///< a whole (defragmented) message
    bool expect_masked = true;                ///< a server reads masked client frames
  };
  explicit WebSocketReader(Limits limits) : limits_(limits) {}

  /// Reads `bytes`, appending complete messages to `out`. Returns false once
  /// the stream is in error (error_code(), error()); later calls read nothing.
  bool feed(std::string_view bytes, std::vector<WsMessage>& out);

  bool failed() const { return error_code_ != 0; }
  uint16_t error_code() const { return error_code_; }
  const std::string& error() const { return error_; }
  /// Bytes received but not yet part of a complete frame.
  std::size_t buffered() const { return buffer_.size(); }

 private:
  bool fail(uint16_t code, std::string what);
  int reject(uint16_t code, std::string what);  // fail(), for read_frame: -1
  // Parses one frame at the front of buffer_: 1 one read, 0 incomplete, -1 error.
  int read_frame(std::vector<WsMessage>& out);

  Limits limits_;
  std::string buffer_;
  bool in_message_ = false;  // a fragmented text or binary message has begun
  WsOpcode message_opcode_ = WsOpcode::kText;
  std::string message_;
  uint16_t error_code_ = 0;
  std::string error_;
};

}  // namespace flisp::monitor_web

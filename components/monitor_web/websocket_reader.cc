#include "components/monitor_web/websocket_reader.h"

namespace flisp::monitor_web {

bool WebSocketReader::fail(uint16_t code, std::string what) {
  error_code_ = code;
  error_ = std::move(what);
  buffer_.clear();
  message_.clear();
  return false;
}

int WebSocketReader::reject(uint16_t code, std::string what) {
  fail(code, std::move(what));
  return -1;
}

bool WebSocketReader::feed(std::string_view bytes, std::vector<WsMessage>& out) {
  if (failed()) return false;
  buffer_.append(bytes);
  for (;;) {
    const int r = read_frame(out);
    if (r < 0) return false;
    if (r == 0) return true;
  }
}

int WebSocketReader::read_frame(std::vector<WsMessage>& out) {
  if (buffer_.size() < 2) return 0;
  const auto byte = [this](std::size_t i) { return static_cast<uint8_t>(buffer_[i]); };
  const bool fin = byte(0) & 0x80;
  const uint8_t rsv = byte(0) & 0x70;
  const uint8_t op = byte(0) & 0x0F;
  const bool masked = byte(1) & 0x80;
  uint64_t size = byte(1) & 0x7F;
  std::size_t header = 2;
  if (rsv != 0) return reject(close_code::kProtocolError, "reserved bits set without a negotiated extension");
  const bool control = op >= 0x8;
  if (op != 0x0 && op != 0x1 && op != 0x2 && op != 0x8 && op != 0x9 && op != 0xA) {
    return reject(close_code::kProtocolError, "unknown opcode " + std::to_string(op));
  }
  if (masked != limits_.expect_masked) {
    return reject(close_code::kProtocolError, masked ? "masked frame from the server" : "unmasked frame from a client");
  }
  if (control && (!fin || size > 125)) {
    return reject(close_code::kProtocolError, "control frame fragmented or longer than 125 bytes");
  }
  if (size == 126) {
    if (buffer_.size() < 4) return 0;
    size = static_cast<uint64_t>(byte(2)) << 8 | byte(3);
    header = 4;
  } else if (size == 127) {
    if (buffer_.size() < 10) return 0;
    size = 0;
    for (std::size_t i = 2; i < 10; ++i) size = size << 8 | byte(i);
    if (size >> 63) return reject(close_code::kProtocolError, "frame length with the most significant bit set");
    header = 10;
  }
  if (!control) {
    if (op == 0x0 && !in_message_) return reject(close_code::kProtocolError, "continuation frame without a message to continue");
    if (op != 0x0 && in_message_) return reject(close_code::kProtocolError, "new data frame inside a fragmented message");
    const uint64_t total = (op == 0x0 ? message_.size() : 0) + size;
    if (total > limits_.max_message_bytes) {
      return reject(close_code::kMessageTooBig, "message of at least " + std::to_string(total) + " bytes, over the limit of " +
                                                  std::to_string(limits_.max_message_bytes));
    }
  }
  const std::size_t mask_at = header;
  if (masked) header += 4;
  if (buffer_.size() < header + size) return 0;
  std::string payload = buffer_.substr(header, static_cast<std::size_t>(size));
  if (masked) {
    for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(payload[i] ^ buffer_[mask_at + i % 4]);
  }
  buffer_.erase(0, header + static_cast<std::size_t>(size));

  if (control) {
    WsMessage m;
    m.opcode = static_cast<WsOpcode>(op);
    if (m.opcode == WsOpcode::kClose) {
      if (payload.size() == 1) return reject(close_code::kProtocolError, "close frame with a 1-byte payload");
      m.close_code = 1005;  // no status code was present
      if (payload.size() >= 2) {
        m.close_code = static_cast<uint16_t>(static_cast<uint8_t>(payload[0]) << 8 | static_cast<uint8_t>(payload[1]));
        if (!is_valid_close_code(m.close_code)) {
          return reject(close_code::kProtocolError, "invalid close code " + std::to_string(m.close_code));
        }
        payload.erase(0, 2);
        if (!is_valid_utf8(payload)) return reject(close_code::kInvalidPayload, "close reason is not UTF-8");
      }
    }
    m.payload = std::move(payload);
    out.push_back(std::move(m));
    return 1;
  }
  if (op != 0x0) {
    message_opcode_ = static_cast<WsOpcode>(op);
    message_ = std::move(payload);
  } else {
    message_ += payload;
  }
  in_message_ = !fin;
  if (fin) {
    if (message_opcode_ == WsOpcode::kText && !is_valid_utf8(message_)) {
      return reject(close_code::kInvalidPayload, "text message is not UTF-8");
    }
    out.push_back(WsMessage{message_opcode_, std::move(message_), 0});
    message_.clear();
  }
  return 1;
}

}  // namespace flisp::monitor_web

// WebSocket frames (RFC 6455 section 5): opcodes, close codes, and frames
// written by either side (a client masks its frames, a server never does).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace flisp::monitor_web {

enum class WsOpcode : uint8_t {
  kContinuation = 0x0,
  kText = 0x1,
  kBinary = 0x2,
  kClose = 0x8,
  kPing = 0x9,
  kPong = 0xA,
};

/// Close status codes (RFC 6455 section 7.4.1).
namespace close_code {
constexpr uint16_t kNormal = 1000;
constexpr uint16_t kGoingAway = 1001;
constexpr uint16_t kProtocolError = 1002;
constexpr uint16_t kUnsupportedData = 1003;
constexpr uint16_t kInvalidPayload = 1007;  ///< e.g. text that is not UTF-8
constexpr uint16_t kPolicyViolation = 1008;
constexpr uint16_t kMessageTooBig = 1009;
constexpr uint16_t kInternalError = 1011;
}  // namespace close_code

/// One frame's bytes. `mask`: the client's masking key (clients must mask,
/// servers must not).
std::string encode_frame(WsOpcode opcode, std::string_view payload, bool fin = true,
                         std::optional<std::array<uint8_t, 4>> mask = std::nullopt);

/// A close frame's payload: the code (big-endian) and a UTF-8 reason, cut to
/// fit the 125 bytes of a control frame.
std::string close_payload(uint16_t code, std::string_view reason);

/// Whether a close code may appear in a close frame (1000-1003, 1007-1014,
/// 3000-4999).
bool is_valid_close_code(uint16_t code);

/// Whether `text` is well-formed UTF-8 (no overlongs, surrogates or code
/// points past U+10FFFF).
bool is_valid_utf8(std::string_view text);

}  // namespace flisp::monitor_web

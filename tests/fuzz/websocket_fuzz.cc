// Fuzz target for what the monitor's server reads from the network
// (components/monitor_web): the bytes as an HTTP request, and as a WebSocket
// client stream read whole and again in pieces whose sizes come from the
// input. libFuzzer's entry point; built with fuzz_driver.cc's standalone main
// (ctest fuzz_websocket_short).
//
// Acceptable: anything but a crash, a hang, an exception, or these (abort):
// pieces that give other messages or another verdict than the whole input, an
// HTTP parse that consumes more than it was given or fails without a 4xx/5xx
// status, a text message that is not UTF-8, a message over the limit, or a
// failure without a close code.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/monitor_web/http_request.h"
#include "components/monitor_web/websocket_frame.h"
#include "components/monitor_web/websocket_reader.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using namespace flisp::monitor_web;

enum Outcome : int { kRejected, kMessages };
int g_outcome = kRejected;

constexpr std::size_t kMaxMessage = 4096;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "websocket_fuzz: %s\n", what);
  std::abort();
}

std::string masked(WsOpcode opcode, const std::string& payload, bool fin = true) {
  return encode_frame(opcode, payload, fin, std::array<uint8_t, 4>{0xA1, 0x02, 0x7F, 0x10});
}

// Seeds: client streams the server accepts (fragments, control frames, long
// lengths, close) and an upgrade request.
std::vector<std::string> seeds() {
  return {
      masked(WsOpcode::kText, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})"),
      masked(WsOpcode::kText, "frag", false) + masked(WsOpcode::kPing, "p") +
          masked(WsOpcode::kContinuation, "ment") + masked(WsOpcode::kClose, close_payload(1000, "bye")),
      masked(WsOpcode::kBinary, std::string(300, 'b')) + masked(WsOpcode::kPong, ""),
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\nContent-Length: 4\r\n\r\nbody",
  };
}

struct Run {
  std::vector<WsMessage> messages;
  bool ok = true;
  uint16_t code = 0;
};

Run read(const std::uint8_t* data, std::size_t size, bool in_pieces) {
  Run run;
  WebSocketReader reader({kMaxMessage, true});
  std::size_t at = 0, piece_index = 0;
  while (at < size && run.ok) {
    const std::size_t piece = in_pieces ? 1 + (data[piece_index++ % size] & 0x1F) : size;
    const std::size_t n = std::min(piece, size - at);
    run.ok = reader.feed(std::string_view(reinterpret_cast<const char*>(data) + at, n), run.messages);
    at += n;
  }
  run.code = reader.error_code();
  if (!run.ok && (run.code == 0 || reader.error().empty())) fail("a failure without a close code or reason");
  return run;
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"websocket_fuzz_driver", "websocket_fuzz_crash.bin",
                                 {"gave no message", "gave messages"}, &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  HttpLimits limits;
  limits.max_header_bytes = 1024;
  limits.max_body_bytes = 256;
  const HttpParseResult http = parse_http_request(text, limits);
  if (http.state == HttpParseResult::State::kComplete && (http.consumed == 0 || http.consumed > size)) {
    fail("an HTTP parse consumed what it was not given");
  }
  if (http.state == HttpParseResult::State::kError && (http.error_status < 400 || http.error.empty())) {
    fail("an HTTP error without a 4xx/5xx status and a reason");
  }

  const Run whole = read(data, size, false);
  const Run pieces = read(data, size, true);
  if (whole.ok != pieces.ok || whole.code != pieces.code || whole.messages.size() != pieces.messages.size()) {
    fail("input in pieces read differently from the whole");
  }
  for (std::size_t i = 0; i < whole.messages.size(); ++i) {
    const WsMessage& m = whole.messages[i];
    if (m.opcode != pieces.messages[i].opcode || m.payload != pieces.messages[i].payload ||
        m.close_code != pieces.messages[i].close_code) {
      fail("pieces gave another message");
    }
    if (m.payload.size() > kMaxMessage) fail("a message over the limit");
    if (m.opcode == WsOpcode::kText && !is_valid_utf8(m.payload)) fail("a text message that is not UTF-8");
  }
  g_outcome = whole.messages.empty() ? kRejected : kMessages;
  return 0;
}

// WebSocket pieces (components/monitor_web): base64 and SHA-1 vectors, the
// RFC 6455 accept key, subprotocol choice, frames written and read both ways
// (masked client frames, 16- and 64-bit lengths, fragmentation with a ping
// inside, close), and bad frames rejected with the RFC's close code.
#include <catch2/catch.hpp>

#include "components/monitor_web/base64.h"
#include "components/monitor_web/websocket_frame.h"
#include "components/monitor_web/websocket_handshake.h"
#include "components/monitor_web/websocket_reader.h"

using namespace flisp::monitor_web;

namespace {

const std::array<uint8_t, 4> kMask{0x12, 0x34, 0x56, 0x78};

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (const char c : bytes) {
    out += digits[static_cast<uint8_t>(c) >> 4];
    out += digits[static_cast<uint8_t>(c) & 15];
  }
  return out;
}

// Reads `bytes` as a server would; the messages, or REQUIREs the failure code.
std::vector<WsMessage> read_all(const std::string& bytes, std::size_t max_message = 1 << 20) {
  WebSocketReader reader({max_message, true});
  std::vector<WsMessage> out;
  INFO(reader.error());
  REQUIRE(reader.feed(bytes, out));
  return out;
}

uint16_t failure_code(const std::string& bytes, std::size_t max_message = 1 << 20) {
  WebSocketReader reader({max_message, true});
  std::vector<WsMessage> out;
  CHECK_FALSE(reader.feed(bytes, out));
  CHECK_FALSE(reader.error().empty());
  return reader.error_code();
}

}  // namespace

TEST_CASE("base64 follows the RFC 4648 test vectors") {
  CHECK(base64_encode("") == "");
  CHECK(base64_encode("f") == "Zg==");
  CHECK(base64_encode("fo") == "Zm8=");
  CHECK(base64_encode("foo") == "Zm9v");
  CHECK(base64_encode("foob") == "Zm9vYg==");
  CHECK(base64_encode("fooba") == "Zm9vYmE=");
  CHECK(base64_encode("foobar") == "Zm9vYmFy");
  CHECK(base64_encode(std::string("\xff\xfe\x00", 3)) == "//4A");
}

TEST_CASE("SHA-1 and the accept key match FIPS 180 and RFC 6455") {
  CHECK(hex(sha1("abc")) == "a9993e364706816aba3e25717850c26c9cd0d89d");
  CHECK(hex(sha1("")) == "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  CHECK(websocket_accept_key("dGhlIHNhbXBsZSBub25jZQ==") == "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
  CHECK(is_valid_websocket_key("dGhlIHNhbXBsZSBub25jZQ=="));
  CHECK_FALSE(is_valid_websocket_key("dGhlIHNhbXBsZSBub25jZQ"));
  CHECK_FALSE(is_valid_websocket_key("dGhlIHNhbXBsZSBub25j*Q=="));
}

TEST_CASE("the first offered subprotocol the server speaks is chosen") {
  const std::vector<std::string> ours{"foxglove.websocket.v1"};
  CHECK(choose_subprotocol("foxglove.websocket.v1", ours) == "foxglove.websocket.v1");
  CHECK(choose_subprotocol("chat, foxglove.websocket.v1 ", ours) == "foxglove.websocket.v1");
  CHECK(choose_subprotocol("chat", ours).empty());
  CHECK(choose_subprotocol("", ours).empty());
}

TEST_CASE("frames of every length encoding round-trip, masked and unmasked") {
  for (const std::size_t size : {0u, 1u, 125u, 126u, 65535u, 65536u, 200000u}) {
    INFO("payload of " << size << " bytes");
    std::string payload(size, '\0');
    for (std::size_t i = 0; i < size; ++i) payload[i] = static_cast<char>(i * 7);
    const std::string masked = encode_frame(WsOpcode::kBinary, payload, true, kMask);
    const std::string header = size < 126 ? "2" : size <= 65535 ? "4" : "10";
    CHECK(masked.size() == size + std::stoul(header) + 4);
    const auto messages = read_all(masked);
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].opcode == WsOpcode::kBinary);
    CHECK(messages[0].payload == payload);
    // A server's frame is unmasked; a client-side reader takes it.
    WebSocketReader client({1 << 20, false});
    std::vector<WsMessage> out;
    REQUIRE(client.feed(encode_frame(WsOpcode::kBinary, payload), out));
    REQUIRE(out.size() == 1);
    CHECK(out[0].payload == payload);
  }
}

TEST_CASE("the RFC 6455 example frames decode") {
  // Section 5.7: a single-frame masked text message "Hello".
  const std::string masked("\x81\x85\x37\xfa\x21\x3d\x7f\x9f\x4d\x51\x58", 11);
  const auto m = read_all(masked);
  REQUIRE(m.size() == 1);
  CHECK(m[0].opcode == WsOpcode::kText);
  CHECK(m[0].payload == "Hello");
  CHECK(encode_frame(WsOpcode::kText, "Hello", true, std::array<uint8_t, 4>{0x37, 0xfa, 0x21, 0x3d}) == masked);
  CHECK(encode_frame(WsOpcode::kText, "Hello") == std::string("\x81\x05Hello", 7));
}

TEST_CASE("fragments join into one message, with a ping answered in between") {
  std::string bytes = encode_frame(WsOpcode::kText, "Hel", false, kMask) +
                      encode_frame(WsOpcode::kPing, "p", true, kMask) +
                      encode_frame(WsOpcode::kContinuation, "lo ", false, kMask) +
                      encode_frame(WsOpcode::kContinuation, "world", true, kMask);
  // Byte by byte: frames split anywhere still read the same.
  WebSocketReader reader({1 << 20, true});
  std::vector<WsMessage> out;
  for (const char c : bytes) REQUIRE(reader.feed(std::string(1, c), out));
  REQUIRE(out.size() == 2);
  CHECK(out[0].opcode == WsOpcode::kPing);
  CHECK(out[0].payload == "p");
  CHECK(out[1].opcode == WsOpcode::kText);
  CHECK(out[1].payload == "Hello world");
  CHECK(reader.buffered() == 0);
}

TEST_CASE("close frames give their code and reason, 1005 when none") {
  auto m = read_all(encode_frame(WsOpcode::kClose, close_payload(1001, "bye"), true, kMask));
  REQUIRE(m.size() == 1);
  CHECK(m[0].opcode == WsOpcode::kClose);
  CHECK(m[0].close_code == 1001);
  CHECK(m[0].payload == "bye");
  m = read_all(encode_frame(WsOpcode::kClose, "", true, kMask));
  REQUIRE(m.size() == 1);
  CHECK(m[0].close_code == 1005);
  CHECK(close_payload(1000, std::string(200, 'x')).size() == 125);
}

TEST_CASE("bad frames are rejected with the close code RFC 6455 asks for") {
  CHECK(failure_code(encode_frame(WsOpcode::kText, "x")) == close_code::kProtocolError);  // unmasked from a client
  std::string rsv = encode_frame(WsOpcode::kText, "x", true, kMask);
  rsv[0] = static_cast<char>(rsv[0] | 0x40);
  CHECK(failure_code(rsv) == close_code::kProtocolError);
  std::string opcode = encode_frame(WsOpcode::kText, "x", true, kMask);
  opcode[0] = static_cast<char>(0x83);
  CHECK(failure_code(opcode) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kPing, "x", false, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kPing, std::string(126, 'x'), true, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kContinuation, "x", true, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kText, "a", false, kMask) + encode_frame(WsOpcode::kBinary, "b", true, kMask)) ==
        close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kClose, "x", true, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kClose, close_payload(1005, ""), true, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kClose, close_payload(999, ""), true, kMask)) == close_code::kProtocolError);
  CHECK(failure_code(encode_frame(WsOpcode::kText, "\xc3\x28", true, kMask)) == close_code::kInvalidPayload);
  CHECK(failure_code(encode_frame(WsOpcode::kBinary, std::string(101, 'x'), true, kMask), 100) == close_code::kMessageTooBig);
  CHECK(failure_code(encode_frame(WsOpcode::kText, std::string(60, 'x'), false, kMask) +
                         encode_frame(WsOpcode::kContinuation, std::string(60, 'x'), true, kMask),
                     100) == close_code::kMessageTooBig);
  // A 64-bit length with its top bit set.
  const std::string huge("\x82\xff\x80\x00\x00\x00\x00\x00\x00\x00", 10);
  CHECK(failure_code(huge) == close_code::kProtocolError);
  // After a failure nothing more is read.
  WebSocketReader reader({1 << 20, true});
  std::vector<WsMessage> out;
  CHECK_FALSE(reader.feed(encode_frame(WsOpcode::kText, "x"), out));
  CHECK_FALSE(reader.feed(encode_frame(WsOpcode::kText, "x", true, kMask), out));
  CHECK(out.empty());
}

TEST_CASE("UTF-8 validation refuses overlongs, surrogates and cut sequences") {
  CHECK(is_valid_utf8("plain ascii"));
  CHECK(is_valid_utf8("\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80"));  // é € 😀
  CHECK_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  CHECK_FALSE(is_valid_utf8("\xed\xa0\x80"));      // surrogate D800
  CHECK_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // past U+10FFFF
  CHECK_FALSE(is_valid_utf8("\xe2\x82"));          // cut short
  CHECK_FALSE(is_valid_utf8("\xff"));
}

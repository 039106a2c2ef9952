// The server's half of the WebSocket opening handshake (RFC 6455 section 4.2).
#pragma once

#include <string>
#include <vector>

namespace flisp::monitor_web {

/// SHA-1 of `bytes` (20 raw bytes), from OpenSSL's libcrypto.
std::string sha1(const std::string& bytes);

/// Sec-WebSocket-Accept for a client's Sec-WebSocket-Key: base64(SHA-1(key +
/// the RFC's GUID)).
std::string websocket_accept_key(const std::string& client_key);

/// Whether a Sec-WebSocket-Key is the base64 of 16 bytes (24 characters, "==" last).
bool is_valid_websocket_key(const std::string& client_key);

/// The first subprotocol the client offers (a comma-separated
/// Sec-WebSocket-Protocol header) that the server supports; "" when none.
std::string choose_subprotocol(const std::string& offered, const std::vector<std::string>& supported);

}  // namespace flisp::monitor_web

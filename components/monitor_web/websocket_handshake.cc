#include "components/monitor_web/websocket_handshake.h"

#include <openssl/sha.h>

#include <algorithm>
#include <cctype>

#include "components/monitor_web/base64.h"

namespace flisp::monitor_web {

std::string sha1(const std::string& bytes) {
  unsigned char digest[SHA_DIGEST_LENGTH];
  SHA1(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), digest);
  return std::string(reinterpret_cast<const char*>(digest), SHA_DIGEST_LENGTH);
}

std::string websocket_accept_key(const std::string& client_key) {
  return base64_encode(sha1(client_key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"));
}

bool is_valid_websocket_key(const std::string& key) {
  if (key.size() != 24 || key.compare(22, 2, "==") != 0) return false;
  return std::all_of(key.begin(), key.begin() + 22, [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
  });
}

std::string choose_subprotocol(const std::string& offered, const std::vector<std::string>& supported) {
  std::size_t start = 0;
  while (start <= offered.size()) {
    std::size_t end = offered.find(',', start);
    if (end == std::string::npos) end = offered.size();
    std::string token = offered.substr(start, end - start);
    const auto first = token.find_first_not_of(" \t");
    const auto last = token.find_last_not_of(" \t");
    token = first == std::string::npos ? "" : token.substr(first, last - first + 1);
    if (std::find(supported.begin(), supported.end(), token) != supported.end()) return token;
    start = end + 1;
  }
  return "";
}

}  // namespace flisp::monitor_web

// HTTP/1.1 requests (RFC 9112) as the monitor's server reads them from a
// connection's input buffer: the request line, header fields and a
// Content-Length body, with limits. Chunked request bodies are refused (the
// monitor's routes take none).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flisp::monitor_web {

struct HttpLimits {
  std::size_t max_header_bytes = 16 * 1024;  ///< request line + header fields + blank line
  std::size_t max_body_bytes = 64 * 1024;
};

struct HttpRequest {
  std::string method;
  std::string target;   ///< as sent, e.g. "/api/health?x=1"
  std::string version;  ///< "HTTP/1.1" or "HTTP/1.0"
  std::vector<std::pair<std::string, std::string>> headers;  ///< names as sent, values trimmed
  std::string body;
  /// The client's IPv4 address ("127.0.0.1"), set by the server (not parsed).
  std::string peer;

  /// The value of the first header field of that name (case-insensitive), or nullptr.
  const std::string* header(std::string_view name) const;
  /// Whether a comma-separated header field holds `token` (case-insensitive),
  /// as "Connection: keep-alive, Upgrade" holds "upgrade".
  bool header_has_token(std::string_view name, std::string_view token) const;
  /// target without its query string.
  std::string path() const;
  /// HTTP/1.1 keeps the connection open unless "Connection: close"; HTTP/1.0
  /// only with "Connection: keep-alive".
  bool keep_alive() const;
};

struct HttpParseResult {
  enum class State { kIncomplete, kComplete, kError };
  State state = State::kIncomplete;
  std::size_t consumed = 0;  ///< bytes of the buffer the complete request took
  HttpRequest request;       ///< when kComplete
  int error_status = 0;      ///< when kError: 400, 413, 431, 501 or 505
  std::string error;         ///< when kError: what is wrong, for the response body
};

/// Parses the request at the front of `buffer`.
HttpParseResult parse_http_request(std::string_view buffer, const HttpLimits& limits);

}  // namespace flisp::monitor_web

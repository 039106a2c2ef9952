// HTTP/1.1 responses: status line, Content-Length, Connection, extra fields.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace flisp::monitor_web {

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra fields
};

/// The reason phrase of a status code ("Not Found"), "" for codes we never send.
const char* http_reason(int status);

/// The response's bytes; `keep_alive` false adds "Connection: close". A HEAD
/// request's response keeps Content-Length but not the body (`head_only`).
std::string serialize_response(const HttpResponse& response, bool keep_alive, bool head_only = false);

}  // namespace flisp::monitor_web

#include "components/monitor_web/http_request.h"

#include <algorithm>
#include <cctype>

namespace flisp::monitor_web {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// RFC 9110 token characters (header field names, methods).
bool is_token(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
  });
}

bool has_control_characters(std::string_view s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && c != '\t') || u == 0x7f;
  });
}

HttpParseResult error(int status, std::string what) {
  HttpParseResult r;
  r.state = HttpParseResult::State::kError;
  r.error_status = status;
  r.error = std::move(what);
  return r;
}

}  // namespace

const std::string* HttpRequest::header(std::string_view name) const {
  for (const auto& [key, value] : headers) {
    if (iequals(key, name)) return &value;
  }
  return nullptr;
}

bool HttpRequest::header_has_token(std::string_view name, std::string_view token) const {
  for (const auto& [key, value] : headers) {
    if (!iequals(key, name)) continue;
    std::string_view rest = value;
    while (!rest.empty()) {
      const std::size_t comma = std::min(rest.find(','), rest.size());
      if (iequals(trim(rest.substr(0, comma)), token)) return true;
      rest.remove_prefix(std::min(comma + 1, rest.size()));
    }
  }
  return false;
}

std::string HttpRequest::path() const { return target.substr(0, target.find('?')); }

bool HttpRequest::keep_alive() const {
  if (version == "HTTP/1.0") return header_has_token("Connection", "keep-alive");
  return !header_has_token("Connection", "close");
}

HttpParseResult parse_http_request(std::string_view buffer, const HttpLimits& limits) {
  // RFC 9112 2.2: a server should ignore empty lines before the request line.
  std::size_t start = 0;
  while (buffer.compare(start, 2, "\r\n") == 0) start += 2;
  const std::size_t end = buffer.find("\r\n\r\n", start);
  if (end == std::string_view::npos) {
    if (buffer.size() - start > limits.max_header_bytes) {
      return error(431, "request header larger than " + std::to_string(limits.max_header_bytes) + " bytes");
    }
    return {};
  }
  if (end + 4 - start > limits.max_header_bytes) {
    return error(431, "request header of " + std::to_string(end + 4 - start) + " bytes, larger than " +
                          std::to_string(limits.max_header_bytes));
  }
  HttpParseResult result;
  HttpRequest& request = result.request;
  const std::string_view head = buffer.substr(start, end - start);
  const std::size_t line_end = std::min(head.find("\r\n"), head.size());
  const std::string_view line = head.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos) {
    return error(400, "malformed request line (expected METHOD TARGET HTTP/1.1)");
  }
  request.method = std::string(line.substr(0, sp1));
  request.target = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
  request.version = std::string(line.substr(sp2 + 1));
  if (!is_token(request.method)) return error(400, "malformed method in the request line");
  if (request.target.empty() || has_control_characters(request.target) ||
      (request.target.front() != '/' && request.target != "*")) {
    return error(400, "malformed request target (expected an absolute path)");
  }
  if (request.version.compare(0, 5, "HTTP/") != 0) return error(400, "malformed HTTP version in the request line");
  if (request.version != "HTTP/1.1" && request.version != "HTTP/1.0") {
    return error(505, "HTTP version " + request.version + " not supported (HTTP/1.1 is)");
  }
  std::size_t pos = line_end + 2;
  while (pos < head.size() + 2 && line_end < head.size()) {
    const std::size_t next = std::min(head.find("\r\n", pos), head.size());
    const std::string_view field = head.substr(pos, next - pos);
    if (!field.empty() && (field.front() == ' ' || field.front() == '\t')) {
      return error(400, "obsolete line folding in header field (line " + std::to_string(request.headers.size() + 2) + ")");
    }
    const std::size_t colon = field.find(':');
    if (colon == std::string_view::npos || !is_token(field.substr(0, colon))) {
      return error(400, "malformed header field (line " + std::to_string(request.headers.size() + 2) + ")");
    }
    const std::string_view value = trim(field.substr(colon + 1));
    if (has_control_characters(value)) {
      return error(400, "control character in header field '" + std::string(field.substr(0, colon)) + "'");
    }
    request.headers.emplace_back(std::string(field.substr(0, colon)), std::string(value));
    if (next >= head.size()) break;
    pos = next + 2;
  }
  if (request.version == "HTTP/1.1" && request.header("Host") == nullptr) {
    return error(400, "missing Host header field (required by HTTP/1.1)");
  }
  if (request.header("Transfer-Encoding") != nullptr) {
    return error(501, "Transfer-Encoding in requests is not supported (send Content-Length)");
  }
  std::size_t body_size = 0;
  bool have_length = false;
  for (const auto& [key, value] : request.headers) {
    if (!iequals(key, "Content-Length")) continue;
    if (value.empty() || value.size() > 18 ||
        !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return error(400, "malformed Content-Length '" + value + "'");
    }
    const std::size_t length = std::stoull(value);
    if (have_length && length != body_size) return error(400, "conflicting Content-Length header fields");
    body_size = length;
    have_length = true;
  }
  if (body_size > limits.max_body_bytes) {
    return error(413, "request body of " + std::to_string(body_size) + " bytes, larger than " +
                          std::to_string(limits.max_body_bytes));
  }
  const std::size_t body_start = end + 4;
  if (buffer.size() - body_start < body_size) return {};
  request.body = std::string(buffer.substr(body_start, body_size));
  result.state = HttpParseResult::State::kComplete;
  result.consumed = body_start + body_size;
  return result;
}

}  // namespace flisp::monitor_web

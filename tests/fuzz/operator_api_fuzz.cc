// Fuzz target for the monitor's login and command routes
// (components/monitor_web/operator_api.h), which read requests from the
// network: the bytes as an HTTP request to /api/login, /api/command and
// /api/session (the literal "SESSION" in the input stands for a live
// session's id, so command bodies are reached), and as base64 text.
//
// Acceptable: anything but a crash, a hang, an exception, or these (abort): a
// status other than 200, 400, 401, 415 and 429, a body that is not JSON, a
// command accepted without the live session, a base64 decoding that does
// not encode back to the same bytes.
#include <cctype>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "components/monitor_web/base64.h"
#include "components/monitor_web/http_request.h"
#include "components/monitor_web/operator_api.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using namespace flisp::monitor_web;

enum Outcome : int { kNoRequest, kRefused, kAccepted };
int g_outcome = kNoRequest;

// Whether `t` from `at` holds one JSON value (RFC 8259; core/json_reader.h
// is too small to judge: it lacks escapes such as \r); advances `at` past it.
bool json_value(const std::string& t, std::size_t& at, int depth = 0) {
  const auto skip = [&] { while (at < t.size() && (t[at] == ' ' || t[at] == '\n' || t[at] == '\r' || t[at] == '\t')) ++at; };
  skip();
  if (at >= t.size() || depth > 64) return false;
  const char c = t[at];
  if (c == '{' || c == '[') {
    const char close = c == '{' ? '}' : ']';
    ++at;
    skip();
    if (at < t.size() && t[at] == close) return ++at, true;
    for (;;) {
      if (c == '{') {
        skip();
        if (at >= t.size() || t[at] != '"' || !json_value(t, at, depth + 1)) return false;
        skip();
        if (at >= t.size() || t[at++] != ':') return false;
      }
      if (!json_value(t, at, depth + 1)) return false;
      skip();
      if (at >= t.size()) return false;
      if (t[at] == close) return ++at, true;
      if (t[at++] != ',') return false;
    }
  }
  if (c == '"') {
    for (++at; at < t.size(); ++at) {
      const unsigned char d = static_cast<unsigned char>(t[at]);
      if (d == '"') return ++at, true;
      if (d < 0x20) return false;
      if (d == '\\') {
        if (++at >= t.size()) return false;
        if (t[at] == 'u') {
          if (at + 4 >= t.size()) return false;
          for (int i = 1; i <= 4; ++i) {
            if (!std::isxdigit(static_cast<unsigned char>(t[at + i]))) return false;
          }
          at += 4;
        } else if (std::string("\"\\/bfnrt").find(t[at]) == std::string::npos) {
          return false;
        }
      }
    }
    return false;
  }
  for (const char* literal : {"true", "false", "null"}) {
    if (t.compare(at, std::strlen(literal), literal) == 0) return at += std::strlen(literal), true;
  }
  const std::size_t start = at;
  while (at < t.size() && std::string("+-0123456789.eE").find(t[at]) != std::string::npos) ++at;
  return at > start;
}

bool is_json(const std::string& text) {
  std::size_t at = 0;
  if (!json_value(text, at)) return false;
  while (at < text.size() && (text[at] == ' ' || text[at] == '\n')) ++at;
  return at == text.size();
}

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "operator_api_fuzz: %s\n", what);
  std::abort();
}

double g_now = 0;
std::unique_ptr<OperatorApi> g_api;
std::string g_session;

void set_up() {
  if (g_api) return;
  OperatorApiOptions options;
  options.password = parse_password_hash(make_password_hash("fuzz", 1000));
  options.session_s = 1e12;  // lives through the run
  g_api = std::make_unique<OperatorApi>(options, [](const OperatorOrder&) {}, [] { return g_now; });
  HttpRequest login;
  login.method = "POST";
  login.headers = {{"Content-Type", "application/json"}};
  login.body = R"({"user":"fuzz","password":"fuzz"})";
  const HttpResponse r = g_api->login(login);
  const std::string& cookie = r.headers.at(0).second;
  g_session = cookie.substr(cookie.find('=') + 1, 32);
}

std::vector<std::string> seeds() {
  const auto post = [](const std::string& path, const std::string& body, const std::string& cookie) {
    return "POST " + path + " HTTP/1.1\r\nHost: h\r\nContent-Type: application/json\r\n" +
           (cookie.empty() ? "" : "Cookie: a=b; " + cookie + "\r\n") + "Content-Length: " +
           std::to_string(body.size()) + "\r\n\r\n" + body;
  };
  return {post("/api/login", R"({"user":"alice","password":"fuzz"})", ""),
          post("/api/login", R"({"user":"al\u0069ce","password":["x"]})", ""),
          post("/api/command", R"({"action":"hold","reason":"r"})", "flisp_session=SESSION"),
          post("/api/command", R"({"action":"resume_mission"})", "flisp_session=SESSION"),
          post("/api/command", R"({"action":"arm"})", "flisp_session=00112233445566778899aabbccddeeff"),
          "GET /api/session HTTP/1.1\r\nHost: h\r\nCookie: flisp_session=SESSION;x=y\r\n\r\n",
          "MDEyMzQ1Njc4OWFiY2RlZg==", "eDh3MA"};
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"operator_api_fuzz_driver", "operator_api_fuzz_crash.bin",
                                 {"no request", "refused", "accepted"}, &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  set_up();
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string bytes;
  if (base64_decode(text, bytes)) {
    std::string padded = text;
    while (!padded.empty() && padded.back() == '=') padded.pop_back();
    std::string again = base64_encode(bytes);
    while (!again.empty() && again.back() == '=') again.pop_back();
    if (again != padded) fail("base64 decoding does not encode back");
  }
  for (std::size_t at = text.find("SESSION"); at != std::string::npos; at = text.find("SESSION", at)) {
    text.replace(at, 7, g_session);
  }
  g_now += 100;  // past the failed-login window each time: every login is checked
  const HttpParseResult parsed = parse_http_request(text, HttpLimits{});
  g_outcome = kNoRequest;
  if (parsed.state != HttpParseResult::State::kComplete) return 0;
  const HttpRequest& request = parsed.request;
  const bool live = cookie_value(request, OperatorApi::kCookie) == g_session;
  for (const HttpResponse& r : {g_api->login(request), g_api->command(request), g_api->session(request)}) {
    if (r.status != 200 && r.status != 400 && r.status != 401 && r.status != 415 && r.status != 429) {
      fail("an unexpected status");
    }
    if (!is_json(r.body)) fail("a response body that is not JSON");
  }
  const HttpResponse command = g_api->command(request);
  if (command.status == 200 && !live) fail("a command accepted without the live session");
  g_outcome = command.status == 200 ? kAccepted : kRefused;
  return 0;
}

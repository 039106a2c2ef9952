// HTTP/1.1 request parsing (components/monitor_web/http_request.h): good
// requests, pipelining, malformed ones (400), oversized headers (431) and
// bodies (413), unsupported versions and chunked bodies.
#include <catch2/catch.hpp>

#include "components/monitor_web/http_request.h"
#include "components/monitor_web/http_response.h"

using namespace flisp::monitor_web;
using State = HttpParseResult::State;

namespace {
HttpParseResult parse(const std::string& text, HttpLimits limits = {}) { return parse_http_request(text, limits); }
}  // namespace

TEST_CASE("a complete GET is parsed with its header fields and query") {
  const std::string text = "GET /api/health?x=1 HTTP/1.1\r\nHost: 127.0.0.1:8765\r\nAccept:  application/json \r\n\r\n";
  const HttpParseResult r = parse(text);
  REQUIRE(r.state == State::kComplete);
  CHECK(r.consumed == text.size());
  CHECK(r.request.method == "GET");
  CHECK(r.request.target == "/api/health?x=1");
  CHECK(r.request.path() == "/api/health");
  CHECK(r.request.version == "HTTP/1.1");
  REQUIRE(r.request.header("accept") != nullptr);
  CHECK(*r.request.header("ACCEPT") == "application/json");
  CHECK(r.request.header("Cookie") == nullptr);
  CHECK(r.request.keep_alive());
}

TEST_CASE("every prefix of a request is incomplete, never an error") {
  const std::string text = "POST /x HTTP/1.1\r\nHost: h\r\nContent-Length: 5\r\n\r\nhello";
  for (std::size_t n = 0; n < text.size(); ++n) {
    INFO("prefix of " << n << " bytes");
    CHECK(parse(text.substr(0, n)).state == State::kIncomplete);
  }
  const HttpParseResult r = parse(text);
  REQUIRE(r.state == State::kComplete);
  CHECK(r.request.body == "hello");
}

TEST_CASE("pipelined requests are consumed one at a time") {
  const std::string first = "GET /a HTTP/1.1\r\nHost: h\r\n\r\n";
  const std::string second = "GET /b HTTP/1.1\r\nHost: h\r\nConnection: close\r\n\r\n";
  const HttpParseResult a = parse(first + second);
  REQUIRE(a.state == State::kComplete);
  CHECK(a.consumed == first.size());
  const HttpParseResult b = parse(second);
  REQUIRE(b.state == State::kComplete);
  CHECK(b.request.path() == "/b");
  CHECK_FALSE(b.request.keep_alive());
}

TEST_CASE("Connection tokens decide keep-alive by version") {
  CHECK_FALSE(parse("GET / HTTP/1.0\r\n\r\n").request.keep_alive());
  CHECK(parse("GET / HTTP/1.0\r\nConnection: Keep-Alive\r\n\r\n").request.keep_alive());
  const HttpParseResult r = parse("GET / HTTP/1.1\r\nHost: h\r\nConnection: keep-alive, Upgrade\r\n\r\n");
  CHECK(r.request.header_has_token("connection", "upgrade"));
  CHECK_FALSE(r.request.header_has_token("connection", "close"));
}

TEST_CASE("malformed requests are 400 with what is wrong") {
  struct Case {
    const char* text;
    int status;
    const char* says;
  };
  const Case cases[] = {
      {"GET /\r\n\r\n", 400, "request line"},
      {"GET  / HTTP/1.1\r\nHost: h\r\n\r\n", 400, "request line"},
      {"GET / HTTP/1.1 extra\r\nHost: h\r\n\r\n", 400, "request line"},
      {"G(T / HTTP/1.1\r\nHost: h\r\n\r\n", 400, "method"},
      {"GET nopath HTTP/1.1\r\nHost: h\r\n\r\n", 400, "request target"},
      {"GET / FTP/1.1\r\nHost: h\r\n\r\n", 400, "HTTP version"},
      {"GET / HTTP/2.0\r\nHost: h\r\n\r\n", 505, "HTTP/2.0"},
      {"GET / HTTP/1.1\r\n\r\n", 400, "Host"},
      {"GET / HTTP/1.1\r\nHost: h\r\nNo colon here\r\n\r\n", 400, "line 3"},
      {"GET / HTTP/1.1\r\nHost : h\r\n\r\n", 400, "malformed header field"},
      {"GET / HTTP/1.1\r\nHost: h\r\n folded\r\n\r\n", 400, "folding"},
      {"GET / HTTP/1.1\r\nHost: h\x01\r\n\r\n", 400, "control character"},
      {"POST / HTTP/1.1\r\nHost: h\r\nContent-Length: -3\r\n\r\n", 400, "Content-Length '-3'"},
      {"POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 3\r\nContent-Length: 4\r\n\r\n", 400, "conflicting"},
      {"POST / HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: chunked\r\n\r\n", 501, "Transfer-Encoding"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const HttpParseResult r = parse(c.text);
    REQUIRE(r.state == State::kError);
    CHECK(r.error_status == c.status);
    CHECK_THAT(r.error, Catch::Contains(c.says));
  }
}

TEST_CASE("oversized headers are 431 even before they end, oversized bodies 413 before they arrive") {
  HttpLimits limits;
  limits.max_header_bytes = 100;
  limits.max_body_bytes = 10;
  const std::string endless = "GET / HTTP/1.1\r\nHost: h\r\nX-Long: " + std::string(200, 'a');
  HttpParseResult r = parse(endless, limits);
  REQUIRE(r.state == State::kError);
  CHECK(r.error_status == 431);
  r = parse("GET / HTTP/1.1\r\nHost: h\r\nX: " + std::string(90, 'a') + "\r\n\r\n", limits);
  CHECK(r.error_status == 431);
  r = parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 11\r\n\r\n", limits);
  REQUIRE(r.state == State::kError);
  CHECK(r.error_status == 413);
  CHECK_THAT(r.error, Catch::Contains("11 bytes"));
  CHECK(parse("POST / HTTP/1.1\r\nHost: h\r\nContent-Length: 10\r\n\r\n0123456789", limits).state == State::kComplete);
}

TEST_CASE("responses carry Content-Length, and Connection: close when asked") {
  HttpResponse response;
  response.status = 404;
  response.body = "nothing";
  const std::string open = serialize_response(response, true);
  CHECK(open.rfind("HTTP/1.1 404 Not Found\r\n", 0) == 0);
  CHECK_THAT(open, Catch::Contains("Content-Length: 7\r\n"));
  CHECK_THAT(open, !Catch::Contains("Connection: close"));
  CHECK(open.substr(open.size() - 11) == "\r\n\r\nnothing");
  const std::string closing = serialize_response(response, false, true);
  CHECK_THAT(closing, Catch::Contains("Connection: close\r\n"));
  CHECK(closing.substr(closing.size() - 4) == "\r\n\r\n");  // HEAD: no body
}

// The login's pieces: PBKDF2 password hashes (checked against Python's
// hashlib, an independent implementation), sessions that expire, the
// failed-login limit, and the login/command routes over real HTTP on
// loopback: a command without a live session is 401, with one it reaches the
// sink with the user and the target of its action.
#include <catch2/catch.hpp>

#include <atomic>
#include <set>
#include <vector>

#include "components/monitor_web/operator_api.h"
#include "components/monitor_web/password_hash.h"
#include "components/monitor_web/session_store.h"
#include "components/monitor_web/web_server.h"
#include "tests/monitor_web/test_client.h"

using namespace flisp::monitor_web;
using flisp::monitor_web::test::HttpReply;
using flisp::monitor_web::test::TestClient;

namespace {

// python3 -c "import hashlib,base64; k=hashlib.pbkdf2_hmac('sha256', b'tunnel secret',
//   b'0123456789abcdef', 1000, 32); print(base64.b64encode(k).decode())"
const char* kPythonHash = "pbkdf2-sha256$1000$MDEyMzQ1Njc4OWFiY2RlZg==$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=";

std::string post(const std::string& path, const std::string& body, const std::string& cookie = "",
                 const std::string& type = "application/json") {
  return "POST " + path + " HTTP/1.1\r\nHost: h\r\nContent-Type: " + type + "\r\n" +
         (cookie.empty() ? "" : "Cookie: theme=dark; " + cookie + "\r\n") +
         "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

std::string header_value(const HttpReply& reply, const std::string& name) {
  const std::size_t at = reply.head.find("\r\n" + name + ": ");
  if (at == std::string::npos) return "";
  const std::size_t start = at + name.size() + 4;
  return reply.head.substr(start, reply.head.find("\r\n", start) - start);
}

}  // namespace

TEST_CASE("password hashes: Python's hashlib agrees; made hashes verify; malformed ones are named") {
  const PasswordHash python = parse_password_hash(kPythonHash);
  CHECK(python.iterations == 1000);
  CHECK(python.salt == "0123456789abcdef");
  CHECK(verify_password(python, "tunnel secret"));
  CHECK_FALSE(verify_password(python, "tunnel secreT"));
  CHECK_FALSE(verify_password(python, ""));

  const std::string made = make_password_hash("hunter2", 2000);
  CHECK(made.rfind("pbkdf2-sha256$2000$", 0) == 0);
  CHECK(verify_password(parse_password_hash(made), "hunter2"));
  CHECK_FALSE(verify_password(parse_password_hash(made), "hunter3"));
  CHECK(make_password_hash("hunter2", 2000) != made);  // a new salt each time

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"sha256$1000$MDEyMzQ1Njc4OWFiY2RlZg==$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=", "expected pbkdf2-sha256$"},
      {"pbkdf2-sha256$lots$MDEyMzQ1Njc4OWFiY2RlZg==$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=", "iterations 'lots'"},
      {"pbkdf2-sha256$10$MDEyMzQ1Njc4OWFiY2RlZg==$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=", "fewer than 1000"},
      {"pbkdf2-sha256$1000$not*base64$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=", "the salt is not base64"},
      {"pbkdf2-sha256$1000$MDEy$x8w0shvvzn4hEb4ZodocDmq5thyUay2IYLdJ7jc30sY=", "salt is shorter than 8"},
      {"pbkdf2-sha256$1000$MDEyMzQ1Njc4OWFiY2RlZg==$", "derived key is not base64"},
      {"pbkdf2-sha256$1000$MDEyMzQ1Njc4OWFiY2RlZg==$eDh3MA==", "derived key is shorter than 16"},
      {"pbkdf2-sha256$1000$MDEyMzQ1Njc4OWFiY2RlZg==", "expected pbkdf2-sha256$"},
  };
  for (const auto& [text, message] : bad) {
    INFO(text);
    CHECK_THROWS_WITH(parse_password_hash(text), Catch::Contains(message));
  }
}

TEST_CASE("sessions: random 128-bit ids that expire; failed logins are limited per window") {
  SessionStore sessions(10.0);
  std::set<std::string> ids;
  for (int i = 0; i < 100; ++i) ids.insert(sessions.create("alice", 0.0));
  CHECK(ids.size() == 100);
  const std::string id = *ids.begin();
  CHECK(id.size() == 32);
  CHECK(id.find_first_not_of("0123456789abcdef") == std::string::npos);
  REQUIRE(sessions.user_of(id, 9.9) != nullptr);
  CHECK(*sessions.user_of(id, 9.9) == "alice");
  CHECK(sessions.user_of("0123", 1.0) == nullptr);
  CHECK(sessions.user_of(id, 10.0) == nullptr);  // expired, and forgotten
  sessions.create("bob", 11.0);                  // forgets every expired session
  CHECK(sessions.size() == 1);

  LoginThrottle throttle(3, 60.0, 4);
  double retry = 0;
  for (double t : {0.0, 1.0, 2.0}) {
    CHECK(throttle.allowed("10.0.0.1", t, retry));
    throttle.record_failure("10.0.0.1", t);
  }
  CHECK_FALSE(throttle.allowed("10.0.0.1", 30.0, retry));
  CHECK(retry == Approx(30.0));
  CHECK(throttle.allowed("10.0.0.2", 30.0, retry));  // the limit is per address
  CHECK(throttle.allowed("10.0.0.1", 60.5, retry));  // the first failure left the window

  // The table is bounded: a flood of addresses forgets the quietest one first,
  // and a fresh failure from a new address always counts.
  LoginThrottle bounded(2, 60.0, 4);
  bounded.record_failure("a", 0.0);
  bounded.record_failure("a", 1.0);
  for (int i = 0; i < 10; ++i) bounded.record_failure("flood" + std::to_string(i), 2.0 + i);
  CHECK(bounded.addresses() == 4);
  CHECK(bounded.allowed("a", 12.0, retry));  // "a" was the quietest: forgotten
  bounded.record_failure("b", 13.0);
  bounded.record_failure("b", 14.0);
  CHECK_FALSE(bounded.allowed("b", 15.0, retry));
  CHECK(bounded.addresses() == 4);
}

TEST_CASE("login and commands over HTTP: 401 without a session, accepted with one, sessions expire") {
  std::atomic<double> now{1000.0};
  std::vector<OperatorOrder> orders;  // written on the server's thread, read after replies
  OperatorApiOptions options;
  options.password = parse_password_hash(kPythonHash);
  options.session_s = 60;
  options.max_failed_logins = 3;
  options.failed_login_window_s = 30;
  OperatorApi api(options, [&](const OperatorOrder& o) { orders.push_back(o); }, [&] { return now.load(); });
  WebServer server(WebServerOptions{});
  server.add_post_route("/api/login", [&](const auto& r) { return api.login(r); });
  server.add_post_route("/api/logout", [&](const auto& r) { return api.logout(r); });
  server.add_post_route("/api/command", [&](const auto& r) { return api.command(r); });
  server.add_route("/api/session", [&](const auto& r) { return api.session(r); });
  server.start();
  TestClient client(server.port());
  const auto send = [&](const std::string& request) {
    client.send_bytes(request);
    return client.read_http();
  };

  HttpReply r = send(post("/api/command", R"({"action":"hold"})"));
  CHECK(r.status == 401);
  CHECK_THAT(r.body, Catch::Contains("commands need a login"));
  CHECK(send(post("/api/command", R"({"action":"hold"})", "flisp_session=00112233445566778899aabbccddeeff")).status == 401);
  CHECK(client.get("/api/session").status == 401);
  CHECK(client.get("/api/command").status == 405);  // commands are POSTs only

  r = send(post("/api/login", R"({"user":"alice","password":"wrong"})"));
  CHECK(r.status == 401);
  CHECK(header_value(r, "Set-Cookie").empty());
  CHECK(send(post("/api/login", "user=alice&password=tunnel+secret", "", "application/x-www-form-urlencoded")).status == 415);
  CHECK(send(post("/api/login", R"({"user":"al ice","password":"tunnel secret"})")).status == 400);
  CHECK(send(post("/api/login", R"({"user":"alice","password":)")).status == 400);

  r = send(post("/api/login", R"({"user":"alice","password":"tunnel secret"})"));
  REQUIRE(r.status == 200);
  const std::string cookie = header_value(r, "Set-Cookie");
  CHECK_THAT(cookie, Catch::StartsWith("flisp_session="));
  CHECK_THAT(cookie, Catch::Contains("; HttpOnly") && Catch::Contains("; SameSite=Strict") &&
                         Catch::Contains("; Max-Age=60") && Catch::Contains("; Path=/"));
  const std::string session = cookie.substr(0, cookie.find(';'));
  CHECK(session.size() == std::string("flisp_session=").size() + 32);

  client.send_bytes("GET /api/session HTTP/1.1\r\nHost: h\r\nCookie: " + session + "\r\n\r\n");
  r = client.read_http();
  CHECK(r.status == 200);
  CHECK(r.body == R"({"user":"alice"})");

  r = send(post("/api/command", R"({"action":"hold","reason":"people ahead"})", session));
  CHECK(r.status == 200);
  r = send(post("/api/command", R"({"action":"pause"})", session));
  CHECK(r.status == 200);
  CHECK(r.body == R"({"sent":"pause","target":""})");
  CHECK(send(post("/api/command", R"({"action":"arm"})", session)).status == 200);
  r = send(post("/api/command", R"({"action":"self_destruct"})", session));
  CHECK(r.status == 400);
  CHECK_THAT(r.body, Catch::Contains("unknown action 'self_destruct'"));
  CHECK(send(post("/api/command", R"({"action":7})", session)).status == 400);
  CHECK(send(post("/api/command", "action=hold", session, "text/plain")).status == 415);
  REQUIRE(orders.size() == 3);
  CHECK(orders[0].verb == OperatorOrder::Verb::kHold);
  CHECK(orders[0].target == "uav");
  CHECK(orders[0].user == "alice");
  CHECK(orders[0].reason == "people ahead");
  CHECK(orders[1].verb == OperatorOrder::Verb::kHold);
  CHECK(orders[1].target == "");  // the mission's pause: every receiver
  CHECK(orders[1].reason == "operator pause from the monitor");
  CHECK(orders[2].verb == OperatorOrder::Verb::kArm);
  CHECK(orders[2].target == "uav");

  now = 1000.0 + 60.0;  // the session's lifetime has passed
  CHECK(send(post("/api/command", R"({"action":"resume"})", session)).status == 401);
  CHECK(orders.size() == 3);

  // Logout ends the session at once.
  r = send(post("/api/login", R"({"user":"bob","password":"tunnel secret"})"));
  const std::string bob = header_value(r, "Set-Cookie").substr(0, header_value(r, "Set-Cookie").find(';'));
  CHECK(send(post("/api/logout", "{}", bob)).status == 200);
  CHECK(send(post("/api/command", R"({"action":"resume"})", bob)).status == 401);

  // Three failures in the window: even the right password is refused, with Retry-After.
  for (int i = 0; i < 3; ++i) CHECK(send(post("/api/login", R"({"user":"eve","password":"guess"})")).status == 401);
  r = send(post("/api/login", R"({"user":"alice","password":"tunnel secret"})"));
  CHECK(r.status == 429);
  CHECK(header_value(r, "Retry-After") == "30");
  now = now + 31.0;
  CHECK(send(post("/api/login", R"({"user":"alice","password":"tunnel secret"})")).status == 200);
  server.stop();
}

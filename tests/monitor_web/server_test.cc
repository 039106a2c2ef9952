// The web server and the Foxglove endpoint over loopback (port 0, read back):
// routes and assets, keep-alive, errors 400/404/405/413/431, the WebSocket
// handshake and subprotocol, ping/pong, close, bad frames; Foxglove
// serverInfo, advertise, subscribe, messageData, status; idle HTTP
// connections closed; and slow clients:
// one that never reads neither stalls publish() nor the other clients, and
// is dropped and counted.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include "components/monitor_web/foxglove_server.h"
#include "components/monitor_web/web_server.h"
#include "core/json_reader.h"
#include "tests/monitor_web/test_client.h"

using namespace flisp::monitor_web;
using namespace std::chrono_literals;
using flisp::monitor_web::test::TestClient;

namespace {

WebServerOptions loopback_options() {
  WebServerOptions o;
  o.bind_address = "127.0.0.1";
  o.port = 0;
  o.subprotocols = {foxglove::kSubprotocol};
  return o;
}

HttpResponse text(const std::string& body) {
  HttpResponse r;
  r.body = body;
  return r;
}

uint32_t le32(const std::string& s, std::size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
uint64_t le64(const std::string& s, std::size_t at) {
  uint64_t v;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}

template <class F>
bool wait_for(F&& condition, std::chrono::milliseconds timeout = 5s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

}  // namespace

TEST_CASE("routes, assets, keep-alive and HTTP errors over loopback") {
  WebServerOptions options = loopback_options();
  options.http.max_header_bytes = 1024;
  options.http.max_body_bytes = 16;
  WebServer server(options);
  server.add_route("/api/ping", [](const HttpRequest& r) { return text("pong " + r.target); });
  server.add_route("/api/fail", [](const HttpRequest&) -> HttpResponse { throw std::runtime_error("broken"); });
  server.add_asset("/app.js", "text/javascript", "console.log(1);");
  server.start();
  REQUIRE(server.port() != 0);

  TestClient client(server.port());
  auto reply = client.get("/api/ping?a=b");
  CHECK(reply.status == 200);
  CHECK(reply.body == "pong /api/ping?a=b");
  reply = client.get("/app.js");  // same connection: keep-alive
  CHECK(reply.status == 200);
  CHECK_THAT(reply.head, Catch::Contains("Content-Type: text/javascript"));
  CHECK(reply.body == "console.log(1);");
  reply = client.get("/nothing");
  CHECK(reply.status == 404);
  CHECK_THAT(reply.body, Catch::Contains("/api/ping"));
  reply = client.get("/api/fail");
  CHECK(reply.status == 500);
  CHECK_THAT(reply.body, Catch::Contains("broken"));
  client.send_bytes("DELETE /api/ping HTTP/1.1\r\nHost: h\r\n\r\n");
  CHECK(client.read_http().status == 405);
  client.send_bytes("HEAD /app.js HTTP/1.1\r\nHost: h\r\n\r\nGET /api/ping HTTP/1.1\r\nHost: h\r\nConnection: close\r\n\r\n");
  reply = client.read_http(5s, true);  // HEAD: Content-Length without the body
  CHECK(reply.status == 200);
  CHECK(reply.body.empty());
  CHECK_THAT(reply.head, Catch::Contains("Content-Length: 15"));
  reply = client.read_http();
  CHECK(reply.body == "pong /api/ping");
  CHECK(client.closed_by_server());

  {
    TestClient half_closed(server.port());  // as `printf 'GET ...' | nc -N` does
    half_closed.send_bytes("GET /api/ping HTTP/1.1\r\nHost: h\r\n\r\n");
    half_closed.finish_sending();
    CHECK(half_closed.read_http().body == "pong /api/ping");
    CHECK(half_closed.closed_by_server());
  }

  const std::pair<std::string, int> bad[] = {
      {"GARBAGE\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nHost: h\r\nX: " + std::string(2000, 'a') + "\r\n\r\n", 431},
      {"POST /api/ping HTTP/1.1\r\nHost: h\r\nContent-Length: 17\r\n\r\n", 413},
  };
  for (const auto& [request, status] : bad) {
    TestClient c(server.port());
    c.send_bytes(request);
    CHECK(c.read_http().status == status);
    CHECK(c.closed_by_server());
  }
  const WebServerStats s = server.stats();
  CHECK(s.bad_requests == 3);
  CHECK(s.connections_accepted == 5);
}

TEST_CASE("an HTTP connection idle past http_idle_timeout_s is closed; a WebSocket one is not") {
  WebServerOptions options = loopback_options();
  options.http_idle_timeout_s = 0.3;
  WebServer server(options);
  foxglove::FoxgloveServer fox(server, "test");
  server.start();
  TestClient idle(server.port());
  TestClient trickle(server.port());
  trickle.send_bytes("GET / HTTP/1.1\r\n");  // and no more
  TestClient websocket(server.port());
  websocket.upgrade("foxglove.websocket.v1");
  CHECK(idle.closed_by_server(5s));
  CHECK(trickle.closed_by_server(5s));
  CHECK(server.stats().idle_connections_closed == 2);
  CHECK(fox.client_count() == 1);
  websocket.send_frame(WsOpcode::kPing, "still here");
  CHECK(websocket.read_message().opcode == WsOpcode::kText);  // serverInfo, then
  WsMessage m = websocket.read_message();
  CHECK(m.opcode == WsOpcode::kPong);
}

TEST_CASE("the WebSocket handshake: accept key, subprotocol, refusals") {
  WebServer server(loopback_options());
  foxglove::FoxgloveServer fox(server, "test");
  server.start();
  {
    TestClient c(server.port());
    const auto reply = c.upgrade("foxglove.websocket.v1");
    CHECK_THAT(reply.head, Catch::Contains("Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n"));
    CHECK_THAT(reply.head, Catch::Contains("Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n"));
  }
  TestClient wrong(server.port());
  wrong.send_bytes("GET / HTTP/1.1\r\nHost: h\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                   "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
                   "Sec-WebSocket-Protocol: chat\r\n\r\n");
  auto reply = wrong.read_http();
  CHECK(reply.status == 400);
  CHECK_THAT(reply.body, Catch::Contains("foxglove.websocket.v1"));
  TestClient old(server.port());
  old.send_bytes("GET / HTTP/1.1\r\nHost: h\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                 "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 8\r\n\r\n");
  reply = old.read_http();
  CHECK(reply.status == 426);
  CHECK_THAT(reply.head, Catch::Contains("Sec-WebSocket-Version: 13"));
  TestClient nokey(server.port());
  nokey.send_bytes("GET / HTTP/1.1\r\nHost: h\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                   "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
  CHECK(nokey.read_http().status == 400);
}

TEST_CASE("more WebSocket clients than max_clients get 503") {
  WebServerOptions options = loopback_options();
  options.max_websocket_clients = 2;
  WebServer server(options);
  foxglove::FoxgloveServer fox(server, "test");
  server.start();
  TestClient a(server.port()), b(server.port()), c(server.port());
  a.upgrade("foxglove.websocket.v1");
  b.upgrade("foxglove.websocket.v1");
  c.send_bytes("GET / HTTP/1.1\r\nHost: h\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
               "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
  CHECK(c.read_http().status == 503);
}

TEST_CASE("ping, close and bad frames on a live connection") {
  WebServer server(loopback_options());
  foxglove::FoxgloveServer fox(server, "test");
  server.start();
  {
    TestClient c(server.port());
    c.upgrade("foxglove.websocket.v1");
    CHECK_THAT(c.read_text(), Catch::Contains("serverInfo"));
    c.send_frame(WsOpcode::kPing, "are you there");
    WsMessage m = c.read_message();
    CHECK(m.opcode == WsOpcode::kPong);
    CHECK(m.payload == "are you there");
    c.send_frame(WsOpcode::kClose, close_payload(1000, "done"));
    m = c.read_message();
    CHECK(m.opcode == WsOpcode::kClose);
    CHECK(m.close_code == 1000);
    CHECK(c.closed_by_server());
  }
  {
    TestClient c(server.port());
    c.upgrade("foxglove.websocket.v1");
    c.read_text();
    c.send_bytes(encode_frame(WsOpcode::kText, "unmasked"));  // clients must mask
    const WsMessage m = c.read_message();
    CHECK(m.opcode == WsOpcode::kClose);
    CHECK(m.close_code == close_code::kProtocolError);
    CHECK_THAT(m.payload, Catch::Contains("unmasked"));
    CHECK(c.closed_by_server());
  }
  CHECK(server.stats().websocket_protocol_errors == 1);
  CHECK(wait_for([&] { return fox.client_count() == 0; }));
}

TEST_CASE("Foxglove: serverInfo, advertise, subscribe, messageData, unsubscribe, status") {
  WebServer server(loopback_options());
  foxglove::FoxgloveServer fox(server, "FLISP test");
  const uint32_t points = fox.add_channel({0, "ugv/points", "protobuf", "foxglove.PointCloud", "c2NoZW1h", "protobuf"});
  const uint32_t path = fox.add_channel({0, "ugv/path", "protobuf", "foxglove.PosesInFrame", "c2NoZW1h", "protobuf"});
  server.start();
  TestClient c(server.port());
  c.upgrade("foxglove.websocket.v1");
  const auto info = flisp::core::parse_json(c.read_text());
  CHECK(info.at("op").text == "serverInfo");
  CHECK(info.at("name").text == "FLISP test");
  CHECK(info.at("capabilities").elements.empty());
  const auto advertised = flisp::core::parse_json(c.read_text());
  CHECK(advertised.at("op").text == "advertise");
  REQUIRE(advertised.at("channels").elements.size() == 2);
  const auto& first = advertised.at("channels").elements[0];
  CHECK(first.at("id").number == points);
  CHECK(first.at("topic").text == "ugv/points");
  CHECK(first.at("encoding").text == "protobuf");
  CHECK(first.at("schemaName").text == "foxglove.PointCloud");
  CHECK(first.at("schema").text == "c2NoZW1h");
  CHECK(first.at("schemaEncoding").text == "protobuf");

  CHECK_FALSE(fox.has_subscribers(path));
  c.send_frame(WsOpcode::kText, R"({"op":"subscribe","subscriptions":[{"id":42,"channelId":)" + std::to_string(path) + "}]}");
  REQUIRE(wait_for([&] { return fox.has_subscribers(path); }));
  fox.publish(points, 1, "not subscribed");
  fox.publish(path, 0x0102030405060708ull, "payload bytes");
  WsMessage m = c.read_message();
  REQUIRE(m.opcode == WsOpcode::kBinary);
  REQUIRE(m.payload.size() == 13 + 13);
  CHECK(m.payload[0] == 0x01);
  CHECK(le32(m.payload, 1) == 42);
  CHECK(le64(m.payload, 5) == 0x0102030405060708ull);
  CHECK(m.payload.substr(13) == "payload bytes");

  // Errors come back as status messages; the connection stays.
  c.send_frame(WsOpcode::kText, R"({"op":"subscribe","subscriptions":[{"id":42,"channelId":1}]})");
  auto status = flisp::core::parse_json(c.read_text());
  CHECK(status.at("op").text == "status");
  CHECK(status.at("level").number == 2);
  CHECK_THAT(status.at("message").text, Catch::Contains("42 is already in use"));
  c.send_frame(WsOpcode::kText, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})");
  CHECK_THAT(flisp::core::parse_json(c.read_text()).at("message").text, Catch::Contains("no channel 99"));
  c.send_frame(WsOpcode::kText, R"({"op":"getParameters","parameterNames":[]})");
  CHECK_THAT(flisp::core::parse_json(c.read_text()).at("message").text, Catch::Contains("not supported"));
  c.send_frame(WsOpcode::kText, "{not json");
  CHECK_THAT(flisp::core::parse_json(c.read_text()).at("message").text, Catch::Contains("not JSON"));
  c.send_frame(WsOpcode::kText, R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})");
  CHECK_THAT(flisp::core::parse_json(c.read_text()).at("message").text, Catch::Contains("\"id\" is not an integer"));
  c.send_frame(WsOpcode::kBinary, std::string("\x01\x00\x00\x00\x00", 5));
  CHECK_THAT(flisp::core::parse_json(c.read_text()).at("message").text, Catch::Contains("clientPublish"));

  c.send_frame(WsOpcode::kText, R"({"op":"unsubscribe","subscriptionIds":[42]})");
  REQUIRE(wait_for([&] { return !fox.has_subscribers(path); }));
  fox.remove_channel(points);
  const auto gone = flisp::core::parse_json(c.read_text());
  CHECK(gone.at("op").text == "unadvertise");
  REQUIRE(gone.at("channelIds").elements.size() == 1);
  CHECK(gone.at("channelIds").elements[0].number == points);
}

TEST_CASE("a client that never reads stalls neither publish() nor the other clients, and is dropped") {
  WebServerOptions options = loopback_options();
  options.send_queue_bytes = 1 << 20;
  options.stall_timeout_s = 1.0;
  WebServer server(options);
  foxglove::FoxgloveServer fox(server, "test");
  const uint32_t channel = fox.add_channel({0, "big", "protobuf", "foxglove.PointCloud", "", ""});
  server.start();
  const std::string subscribe = R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(channel) + "}]}";
  TestClient slow(server.port(), 4096);  // a small receive buffer, never read after the handshake
  slow.upgrade("foxglove.websocket.v1");
  slow.send_frame(WsOpcode::kText, subscribe);
  TestClient fast(server.port());
  fast.upgrade("foxglove.websocket.v1");
  fast.read_text();
  fast.read_text();
  fast.send_frame(WsOpcode::kText, subscribe);
  REQUIRE(wait_for([&] { return fox.subscription_count() == 2; }));

  // 200 messages of 64 KiB: 12.5 MiB, far more than the slow client's queue
  // and socket buffers hold. The fast client reads every one, in order.
  const std::string payload(64 * 1024, 'p');
  std::atomic<int> received{0};
  std::atomic<bool> reading{true};
  std::thread reader([&] {
    try {
      while (received.load() < 200) {
        WsMessage m = fast.read_message(10s);
        if (m.opcode != WsOpcode::kBinary) continue;
        if (le64(m.payload, 5) != static_cast<uint64_t>(received.load())) break;  // one was lost
        ++received;
      }
    } catch (const std::runtime_error&) {  // timed out: `received` tells
    }
    reading = false;
  });
  for (uint64_t i = 0; i < 200; ++i) {
    fox.publish(channel, i, payload);
    // Paced like a sensor, a few messages ahead of the fast reader (its queue
    // holds 16), so only the slow client's queue overflows.
    while (reading && received.load() + 8 < static_cast<int>(i)) std::this_thread::sleep_for(1ms);
  }
  reader.join();
  CHECK(received.load() == 200);
  WebServerStats s = server.stats();
  INFO("dropped data messages " << s.data_messages_dropped << ", slow clients " << s.slow_clients_dropped
                                << ", open connections " << s.open_connections);
  CHECK(s.data_messages_dropped > 0);  // the slow client's, oldest first
  // The slow client reads none: once the kernel's socket buffers are full too,
  // bytes wait in its queue, and after the stall timeout it is dropped. The
  // fast client leaves the channel; the data goes on for the slow one alone.
  fast.send_frame(WsOpcode::kText, R"({"op":"unsubscribe","subscriptionIds":[1]})");
  REQUIRE(wait_for([&] { return fox.subscription_count() == 1; }));
  const bool dropped = wait_for([&] {
    fox.publish(channel, 0, payload);
    return server.stats().slow_clients_dropped == 1;
  }, 20s);
  CHECK(dropped);
  CHECK(wait_for([&] { return fox.client_count() == 1; }));
  CHECK(slow.closed_by_server(5s));
}

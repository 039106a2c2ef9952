// The monitor's HTTP/1.1 and WebSocket server over POSIX sockets: one
// poll-based event-loop thread accepts connections, reads requests, answers
// GET and POST routes and in-memory static assets, upgrades WebSocket requests on "/"
// and hands their messages to a WebSocketHandler.
//
// Never blocked by a client: sockets are non-blocking, and each connection
// has a bounded SendQueue. Data messages to a full queue drop the oldest data
// messages; a client whose queue cannot take a control message, or that has
// not read anything for `stall_timeout_s` with bytes waiting, is disconnected
// and counted (stats().slow_clients_dropped). Sending is thread-safe and
// never waits for the network.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "components/monitor_web/http_request.h"
#include "components/monitor_web/http_response.h"
#include "components/monitor_web/websocket_reader.h"

namespace flisp::monitor_web {

using ConnectionId = uint64_t;

/// Called on the event-loop thread, never under the server's lock, so it may
/// call the server's send functions.
class WebSocketHandler {
 public:
  virtual ~WebSocketHandler() = default;
  virtual void on_open(ConnectionId id, const std::string& subprotocol) = 0;
  /// A complete text or binary message.
  virtual void on_message(ConnectionId id, const WsMessage& message) = 0;
  /// The connection is gone (closed by either side, failed, or dropped as slow).
  virtual void on_close(ConnectionId id) = 0;
};

struct WebServerOptions {
  std::string bind_address = "127.0.0.1";
  uint16_t port = 0;  ///< 0: any free port (port() tells which)
  HttpLimits http;
  std::size_t max_connections = 64;        ///< open sockets, HTTP and WebSocket; more are refused
  std::size_t max_websocket_clients = 8;   ///< more upgrade requests get 503
  std::size_t send_queue_bytes = 16u << 20;  ///< per connection
  std::size_t max_websocket_message_bytes = 1u << 20;  ///< from a client
  double stall_timeout_s = 10.0;  ///< a client with bytes waiting that reads none for this long is dropped
  /// An HTTP (not WebSocket) connection that sends nothing for this long is
  /// closed, so idle or trickling clients cannot hold max_connections.
  double http_idle_timeout_s = 30.0;
  /// Subprotocols the WebSocket endpoint speaks; a client must offer one of them.
  std::vector<std::string> subprotocols;
};

struct WebServerStats {
  uint64_t connections_accepted = 0;
  uint64_t connections_refused = 0;  ///< over max_connections
  uint64_t http_requests = 0;
  uint64_t bad_requests = 0;  ///< answered 4xx/5xx because the request was malformed or too large
  uint64_t websocket_protocol_errors = 0;
  uint64_t slow_clients_dropped = 0;
  uint64_t idle_connections_closed = 0;
  uint64_t data_messages_dropped = 0;
  std::size_t open_connections = 0;
  std::size_t websocket_clients = 0;
};

class WebServer {
 public:
  using Route = std::function<HttpResponse(const HttpRequest&)>;

  explicit WebServer(WebServerOptions options);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  /// Before start(): a GET (and HEAD) route, and a static asset served as is.
  void add_route(const std::string& path, Route route);
  /// Before start(): a POST route (its request's body, up to HttpLimits::max_body_bytes).
  void add_post_route(const std::string& path, Route route);
  void add_asset(const std::string& path, const std::string& content_type, std::string body);
  void set_websocket_handler(WebSocketHandler* handler);

  /// Binds and listens (std::runtime_error naming the address, port and
  /// cause), then starts the event-loop thread.
  void start();
  /// Ends the event loop and closes every connection (no on_close calls).
  void stop();
  uint16_t port() const { return port_; }

  /// Queues a text message (never dropped). False when the connection is
  /// gone or too slow to take it (then it is dropped).
  bool send_text(ConnectionId id, const std::string& text);
  /// Queues a binary data message, dropping older data messages if the
  /// client's queue is full. False when the connection is gone.
  bool send_binary_data(ConnectionId id, const std::string& bytes);
  WebServerStats stats() const;

 private:
  struct Connection;
  void run();
  void accept_connections();
  enum class ReadResult { kOpen, kEndOfStream, kFailed };
  // Reads what the socket has.
  ReadResult read_from(Connection& c);
  bool write_to(Connection& c);
  void handle_http(ConnectionId id, Connection& c);
  // The response to one request; `upgraded` set when it switched to WebSocket.
  HttpResponse respond(Connection& c, const HttpRequest& request, bool& upgraded,
                       std::string& subprotocol);
  void handle_websocket(ConnectionId id, Connection& c, std::string_view bytes);
  bool queue_control(Connection& c, std::string bytes);  // under mutex_
  void wake();
  void remove(ConnectionId id, bool notify);

  WebServerOptions options_;
  std::map<std::string, Route> routes_;
  std::map<std::string, Route> post_routes_;
  std::map<std::string, HttpResponse> assets_;
  WebSocketHandler* handler_ = nullptr;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;

  mutable std::mutex mutex_;  // connections_ (structure, send queues, flags) and stats_
  std::map<ConnectionId, std::unique_ptr<Connection>> connections_;
  ConnectionId next_id_ = 1;
  WebServerStats stats_;
};

}  // namespace flisp::monitor_web

#include "components/monitor_web/web_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "components/monitor_web/send_queue.h"
#include "components/monitor_web/websocket_frame.h"
#include "components/monitor_web/websocket_handshake.h"

namespace flisp::monitor_web {

using SteadyClock = std::chrono::steady_clock;

struct WebServer::Connection {
  Connection(int socket, std::size_t queue_bytes, std::string address)
      : fd(socket), peer(std::move(address)), out(queue_bytes) {}
  int fd;
  std::string peer;  // the client's address, for the routes (HttpRequest::peer)
  // Event-loop thread only.
  std::string in;
  std::unique_ptr<WebSocketReader> reader;  // once upgraded
  // Under mutex_.
  SendQueue out;
  bool websocket = false;
  bool close_after_write = false;  // no more reading; closed once `out` is written
  bool drop = false;               // close now (too slow, or failed)
  bool close_sent = false;
  SteadyClock::time_point last_progress = SteadyClock::now();  // of writing, while `out` is not empty
  SteadyClock::time_point last_request_bytes = SteadyClock::now();  // HTTP only: idle since
};

WebServer::WebServer(WebServerOptions options) : options_(std::move(options)) {}

WebServer::~WebServer() { stop(); }

void WebServer::add_route(const std::string& path, Route route) { routes_[path] = std::move(route); }

void WebServer::add_post_route(const std::string& path, Route route) { post_routes_[path] = std::move(route); }

void WebServer::add_asset(const std::string& path, const std::string& content_type, std::string body) {
  HttpResponse response;
  response.content_type = content_type;
  response.body = std::move(body);
  assets_[path] = std::move(response);
}

void WebServer::set_websocket_handler(WebSocketHandler* handler) { handler_ = handler; }

void WebServer::start() {
  const std::string where = options_.bind_address + ":" + std::to_string(options_.port);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(options_.port);
  if (inet_pton(AF_INET, options_.bind_address.c_str(), &address.sin_addr) != 1) {
    throw std::runtime_error("HTTP server: '" + options_.bind_address + "' is not an IPv4 address");
  }
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error("HTTP server: socket(): " + std::string(std::strerror(errno)));
  const int yes = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(listen_fd_, 64) != 0) {
    const std::string cause = std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw std::runtime_error("HTTP server: cannot listen on " + where + ": " + cause);
  }
  socklen_t length = sizeof address;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
}

void WebServer::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  wake();
  thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, c] : connections_) ::close(c->fd);
  connections_.clear();
  ::close(listen_fd_);
  ::close(wake_fd_);
  listen_fd_ = wake_fd_ = -1;
}

void WebServer::wake() {
  const uint64_t one = 1;
  // A failed write (the counter is full) still leaves the loop woken.
  if (wake_fd_ >= 0 && write(wake_fd_, &one, sizeof one) < 0) return;
}

bool WebServer::queue_control(Connection& c, std::string bytes) {
  if (c.drop) return false;
  if (c.out.empty()) c.last_progress = SteadyClock::now();
  if (c.out.push_control(std::move(bytes))) return true;
  c.drop = true;
  ++stats_.slow_clients_dropped;
  return false;
}

bool WebServer::send_text(ConnectionId id, const std::string& text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(id);
    if (it == connections_.end() || !it->second->websocket || it->second->close_after_write) return false;
    if (!queue_control(*it->second, encode_frame(WsOpcode::kText, text))) {
      wake();
      return false;
    }
  }
  wake();
  return true;
}

bool WebServer::send_binary_data(ConnectionId id, const std::string& bytes) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(id);
    if (it == connections_.end() || !it->second->websocket || it->second->close_after_write || it->second->drop) {
      return false;
    }
    Connection& c = *it->second;
    if (c.out.empty()) c.last_progress = SteadyClock::now();
    stats_.data_messages_dropped += c.out.push_data(encode_frame(WsOpcode::kBinary, bytes));
  }
  wake();
  return true;
}

WebServerStats WebServer::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  WebServerStats s = stats_;
  s.open_connections = connections_.size();
  s.websocket_clients = 0;
  for (const auto& [id, c] : connections_) s.websocket_clients += c->websocket ? 1 : 0;
  return s;
}

void WebServer::remove(ConnectionId id, bool notify) {
  bool was_websocket = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(id);
    if (it == connections_.end()) return;
    was_websocket = it->second->websocket;
    ::close(it->second->fd);
    connections_.erase(it);
  }
  if (notify && was_websocket && handler_ != nullptr) handler_->on_close(id);
}

void WebServer::accept_connections() {
  for (;;) {
    sockaddr_in from{};
    socklen_t from_size = sizeof from;
    const int fd = accept4(listen_fd_, reinterpret_cast<sockaddr*>(&from), &from_size, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;  // EAGAIN, or a connection that failed before we took it
    char address[INET_ADDRSTRLEN] = "";
    inet_ntop(AF_INET, &from.sin_addr, address, sizeof address);
    std::lock_guard<std::mutex> lock(mutex_);
    if (connections_.size() >= options_.max_connections) {
      ::close(fd);
      ++stats_.connections_refused;
      continue;
    }
    connections_[next_id_++] = std::make_unique<Connection>(fd, options_.send_queue_bytes, address);
    ++stats_.connections_accepted;
  }
}

WebServer::ReadResult WebServer::read_from(Connection& c) {
  char buffer[65536];
  // At most 1 MiB per turn, so one busy client cannot starve the others.
  for (int turn = 0; turn < 16; ++turn) {
    const ssize_t n = recv(c.fd, buffer, sizeof buffer, 0);
    if (n == 0) return ReadResult::kEndOfStream;
    if (n < 0) {
      return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR ? ReadResult::kOpen : ReadResult::kFailed;
    }
    c.in.append(buffer, static_cast<std::size_t>(n));
    if (static_cast<std::size_t>(n) < sizeof buffer) break;
  }
  return ReadResult::kOpen;
}

bool WebServer::write_to(Connection& c) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (!c.out.empty()) {
    const ssize_t n = send(c.fd, c.out.front_data(), c.out.front_size(), MSG_NOSIGNAL);
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    c.out.consume(static_cast<std::size_t>(n));
    c.last_progress = SteadyClock::now();
  }
  return true;
}

HttpResponse WebServer::respond(Connection& c, const HttpRequest& request, bool& upgraded,
                                std::string& subprotocol) {
  const auto text = [](int status, const std::string& body) {
    HttpResponse r;
    r.status = status;
    r.body = body + "\n";
    return r;
  };
  const std::string path = request.path();
  if (request.header_has_token("Upgrade", "websocket")) {
    if (handler_ == nullptr || path != "/") return text(404, "no WebSocket endpoint at " + path + " (it is at /)");
    if (request.method != "GET" || !request.header_has_token("Connection", "upgrade")) {
      return text(400, "a WebSocket upgrade is a GET with \"Connection: Upgrade\"");
    }
    const std::string* version = request.header("Sec-WebSocket-Version");
    if (version == nullptr || *version != "13") {
      HttpResponse r = text(426, "WebSocket version 13 is required");
      r.headers.emplace_back("Sec-WebSocket-Version", "13");
      return r;
    }
    const std::string* key = request.header("Sec-WebSocket-Key");
    if (key == nullptr || !is_valid_websocket_key(*key)) {
      return text(400, "missing or malformed Sec-WebSocket-Key");
    }
    const std::string* offered = request.header("Sec-WebSocket-Protocol");
    if (!options_.subprotocols.empty()) {
      subprotocol = choose_subprotocol(offered != nullptr ? *offered : "", options_.subprotocols);
      if (subprotocol.empty()) {
        std::string names;
        for (const auto& p : options_.subprotocols) names += (names.empty() ? "" : ", ") + p;
        return text(400, "no supported WebSocket subprotocol offered (this server speaks " + names + ")");
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t clients = 0;
    for (const auto& [other, conn] : connections_) clients += conn->websocket ? 1 : 0;
    if (clients >= options_.max_websocket_clients) {
      return text(503, "too many WebSocket clients (max_clients " + std::to_string(options_.max_websocket_clients) + ")");
    }
    HttpResponse r;
    r.status = 101;
    r.headers = {{"Upgrade", "websocket"}, {"Connection", "Upgrade"}, {"Sec-WebSocket-Accept", websocket_accept_key(*key)}};
    if (!subprotocol.empty()) r.headers.emplace_back("Sec-WebSocket-Protocol", subprotocol);
    c.websocket = true;
    upgraded = true;
    return r;
  }
  const auto post = post_routes_.find(path);
  if (post != post_routes_.end() && request.method != "POST") {
    HttpResponse r = text(405, "method " + request.method + " not allowed at " + path + " (POST)");
    r.headers.emplace_back("Allow", "POST");
    return r;
  }
  if (post == post_routes_.end() && request.method != "GET" && request.method != "HEAD") {
    HttpResponse r = text(405, "method " + request.method + " not allowed (GET, HEAD)");
    r.headers.emplace_back("Allow", "GET, HEAD");
    return r;
  }
  if (const auto asset = assets_.find(path); asset != assets_.end()) return asset->second;
  const auto get = routes_.find(path);
  const Route* route = post != post_routes_.end() ? &post->second : get != routes_.end() ? &get->second : nullptr;
  if (route != nullptr) {
    try {
      return (*route)(request);
    } catch (const std::exception& e) {
      return text(500, std::string("error in ") + path + ": " + e.what());
    }
  }
  std::string known;
  for (const auto& [p, r] : routes_) known += " " + p;
  for (const auto& [p, r] : post_routes_) known += " " + p + " (POST)";
  for (const auto& [p, r] : assets_) known += " " + p;
  return text(404, "nothing at " + path + "; served here:" + known);
}

void WebServer::handle_http(ConnectionId id, Connection& c) {
  for (;;) {
    const HttpParseResult parsed = parse_http_request(c.in, options_.http);
    if (parsed.state == HttpParseResult::State::kIncomplete) return;
    if (parsed.state == HttpParseResult::State::kError) {
      HttpResponse r;
      r.status = parsed.error_status;
      r.body = parsed.error + "\n";
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.bad_requests;
      queue_control(c, serialize_response(r, false));
      c.close_after_write = true;  // the stream cannot be resynchronised
      c.in.clear();
      return;
    }
    c.in.erase(0, parsed.consumed);
    bool upgraded = false;
    std::string subprotocol;
    HttpRequest request = parsed.request;
    request.peer = c.peer;
    const HttpResponse response = respond(c, request, upgraded, subprotocol);
    const bool keep_alive = parsed.request.keep_alive();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.http_requests;
      queue_control(c, serialize_response(response, keep_alive || upgraded, parsed.request.method == "HEAD"));
      if (!keep_alive && !upgraded) c.close_after_write = true;
    }
    if (upgraded) {
      WebSocketReader::Limits limits;
      limits.max_message_bytes = options_.max_websocket_message_bytes;
      c.reader = std::make_unique<WebSocketReader>(limits);
      if (handler_ != nullptr) handler_->on_open(id, subprotocol);
      std::string rest;
      rest.swap(c.in);
      if (!rest.empty()) handle_websocket(id, c, rest);
      return;
    }
    if (c.close_after_write) return;
  }
}

void WebServer::handle_websocket(ConnectionId id, Connection& c, std::string_view bytes) {
  std::vector<WsMessage> messages;
  const bool ok = c.reader->feed(bytes, messages);
  for (const WsMessage& m : messages) {
    if (m.opcode == WsOpcode::kPing) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!c.close_sent) queue_control(c, encode_frame(WsOpcode::kPong, m.payload));
    } else if (m.opcode == WsOpcode::kClose) {
      // Echo the code (none when the client sent none), then close.
      std::lock_guard<std::mutex> lock(mutex_);
      if (!c.close_sent) {
        queue_control(c, encode_frame(WsOpcode::kClose, m.close_code == 1005 ? "" : close_payload(m.close_code, "")));
        c.close_sent = true;
      }
      c.close_after_write = true;
      return;
    } else if (m.opcode == WsOpcode::kText || m.opcode == WsOpcode::kBinary) {
      if (handler_ != nullptr) handler_->on_message(id, m);
    }
  }
  if (!ok) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.websocket_protocol_errors;
    if (!c.close_sent) queue_control(c, encode_frame(WsOpcode::kClose, close_payload(c.reader->error_code(), c.reader->error())));
    c.close_sent = true;
    c.close_after_write = true;
  }
}

void WebServer::run() {
  std::vector<pollfd> fds;
  std::vector<ConnectionId> ids;
  const auto stall_timeout = std::chrono::duration<double>(options_.stall_timeout_s);
  const auto idle_timeout = std::chrono::duration<double>(options_.http_idle_timeout_s);
  while (!stopping_) {
    fds.clear();
    ids.clear();
    fds.push_back({listen_fd_, POLLIN, 0});
    fds.push_back({wake_fd_, POLLIN, 0});
    std::vector<ConnectionId> to_close;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto now = SteadyClock::now();
      for (auto& [id, c] : connections_) {
        if (!c->out.empty() && now - c->last_progress > stall_timeout && !c->drop) {
          c->drop = true;
          ++stats_.slow_clients_dropped;
        }
        if (!c->websocket && !c->drop && c->out.empty() && now - c->last_request_bytes > idle_timeout) {
          c->drop = true;
          ++stats_.idle_connections_closed;
        }
        if (c->drop || (c->close_after_write && c->out.empty())) {
          to_close.push_back(id);
          continue;
        }
        short events = c->close_after_write ? 0 : POLLIN;
        if (!c->out.empty()) events |= POLLOUT;
        fds.push_back({c->fd, events, 0});
        ids.push_back(id);
      }
    }
    for (const ConnectionId id : to_close) remove(id, true);
    if (poll(fds.data(), fds.size(), 100) < 0 && errno != EINTR) break;
    if (fds[1].revents & POLLIN) {
      uint64_t count = 0;
      if (read(wake_fd_, &count, sizeof count) < 0) count = 0;  // nothing to reset
    }
    if (fds[0].revents & POLLIN) accept_connections();
    for (std::size_t i = 2; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      const ConnectionId id = ids[i - 2];
      Connection* c = nullptr;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = connections_.find(id);
        if (it == connections_.end()) continue;
        c = it->second.get();
      }
      bool alive = true;
      bool ended = false;  // the peer will send no more, and may still read
      if (fds[i].revents & POLLOUT) alive = write_to(*c);
      if (alive && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) {
        const std::size_t before = c->in.size();
        const ReadResult read = read_from(*c);
        alive = read != ReadResult::kFailed && !(fds[i].revents & POLLERR);
        ended = read == ReadResult::kEndOfStream;
        if (c->in.size() > before) {
          c->last_request_bytes = SteadyClock::now();
          if (c->reader) {
            std::string bytes;
            bytes.swap(c->in);
            handle_websocket(id, *c, bytes);
          } else {
            handle_http(id, *c);
          }
        }
      }
      if (alive && ended) {
        // A request followed by a half-close still gets its response.
        std::lock_guard<std::mutex> lock(mutex_);
        c->close_after_write = true;
        alive = !c->out.empty();
      }
      if (!alive) remove(id, true);
    }
  }
}

}  // namespace flisp::monitor_web

// A Foxglove WebSocket protocol v1 server on a WebServer: greets each client
// with serverInfo and the advertised channels, keeps each client's
// subscriptions, and sends a published message to every client subscribed to
// its channel as a messageData frame (dropped, oldest first, for a client
// that does not keep up: WebServer::send_binary_data). Bad requests get a
// status message of level error; the connection stays open.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "components/monitor_web/foxglove_protocol.h"
#include "components/monitor_web/web_server.h"

namespace flisp::monitor_web::foxglove {

class FoxgloveServer : public WebSocketHandler {
 public:
  /// Registers itself as `server`'s WebSocket handler (before server.start()).
  FoxgloveServer(WebServer& server, std::string name);
  /// Stops the server: its thread calls this handler.
  ~FoxgloveServer() override { server_.stop(); }
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  /// Advertises a channel to every client; returns its id (from 1).
  uint32_t add_channel(Channel channel);
  /// Unadvertises it; its subscriptions end.
  void remove_channel(uint32_t channel_id);
  std::vector<Channel> channels() const;

  /// Whether any client is subscribed (so a caller converts only then).
  bool has_subscribers(uint32_t channel_id) const;
  /// Sends `payload` to the channel's subscribers. Thread-safe.
  void publish(uint32_t channel_id, uint64_t receive_time_ns, std::string_view payload);
  /// A status message to every client. Thread-safe.
  void broadcast_status(StatusLevel level, const std::string& message);

  std::size_t client_count() const;
  std::size_t subscription_count() const;

  void on_open(ConnectionId id, const std::string& subprotocol) override;
  void on_message(ConnectionId id, const WsMessage& message) override;
  void on_close(ConnectionId id) override;

 private:
  WebServer& server_;
  std::string name_;
  std::string session_id_;
  mutable std::mutex mutex_;
  std::map<uint32_t, Channel> channels_;
  uint32_t next_channel_id_ = 1;
  // Per client: subscription id -> channel id.
  std::map<ConnectionId, std::map<uint32_t, uint32_t>> clients_;
};

}  // namespace flisp::monitor_web::foxglove

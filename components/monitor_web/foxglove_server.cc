#include "components/monitor_web/foxglove_server.h"

#include <chrono>
#include <stdexcept>

namespace flisp::monitor_web::foxglove {

FoxgloveServer::FoxgloveServer(WebServer& server, std::string name)
    : server_(server),
      name_(std::move(name)),
      // A new session id per server start tells clients to drop what they cached.
      session_id_(std::to_string(std::chrono::system_clock::now().time_since_epoch().count())) {
  server_.set_websocket_handler(this);
}

uint32_t FoxgloveServer::add_channel(Channel channel) {
  std::vector<ConnectionId> clients;
  std::string message;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    channel.id = next_channel_id_++;
    channels_[channel.id] = channel;
    for (const auto& [id, subscriptions] : clients_) clients.push_back(id);
    message = advertise({channel});
  }
  for (const ConnectionId id : clients) server_.send_text(id, message);
  return channel.id;
}

void FoxgloveServer::remove_channel(uint32_t channel_id) {
  std::vector<ConnectionId> clients;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (channels_.erase(channel_id) == 0) return;
    for (auto& [id, subscriptions] : clients_) {
      for (auto it = subscriptions.begin(); it != subscriptions.end();) {
        it = it->second == channel_id ? subscriptions.erase(it) : std::next(it);
      }
      clients.push_back(id);
    }
  }
  const std::string message = unadvertise({channel_id});
  for (const ConnectionId id : clients) server_.send_text(id, message);
}

std::vector<Channel> FoxgloveServer::channels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Channel> out;
  for (const auto& [id, channel] : channels_) out.push_back(channel);
  return out;
}

bool FoxgloveServer::has_subscribers(uint32_t channel_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [id, subscriptions] : clients_) {
    for (const auto& [subscription, channel] : subscriptions) {
      if (channel == channel_id) return true;
    }
  }
  return false;
}

void FoxgloveServer::publish(uint32_t channel_id, uint64_t receive_time_ns, std::string_view payload) {
  std::vector<std::pair<ConnectionId, uint32_t>> targets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, subscriptions] : clients_) {
      for (const auto& [subscription, channel] : subscriptions) {
        if (channel == channel_id) targets.emplace_back(id, subscription);
      }
    }
  }
  for (const auto& [id, subscription] : targets) {
    server_.send_binary_data(id, message_data(subscription, receive_time_ns, payload));
  }
}

void FoxgloveServer::broadcast_status(StatusLevel level, const std::string& message) {
  std::vector<ConnectionId> clients;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, subscriptions] : clients_) clients.push_back(id);
  }
  const std::string text = status(level, message);
  for (const ConnectionId id : clients) server_.send_text(id, text);
}

std::size_t FoxgloveServer::client_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return clients_.size();
}

std::size_t FoxgloveServer::subscription_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& [id, subscriptions] : clients_) n += subscriptions.size();
  return n;
}

void FoxgloveServer::on_open(ConnectionId id, const std::string& /*subprotocol: checked by the WebServer*/) {
  std::vector<Channel> channels;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    clients_[id];
    for (const auto& [channel_id, channel] : channels_) channels.push_back(channel);
  }
  server_.send_text(id, server_info(name_, {}, session_id_));
  if (!channels.empty()) server_.send_text(id, advertise(channels));
}

void FoxgloveServer::on_message(ConnectionId id, const WsMessage& message) {
  if (message.opcode == WsOpcode::kBinary) {
    server_.send_text(id, status(StatusLevel::kError,
                                 "binary client messages are not accepted (this server has no clientPublish or services)"));
    return;
  }
  ClientRequest request;
  try {
    request = parse_client_request(message.payload);
  } catch (const std::invalid_argument& e) {
    server_.send_text(id, status(StatusLevel::kError, std::string("bad request: ") + e.what()));
    return;
  }
  std::vector<std::string> problems;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& subscriptions = clients_[id];
    if (request.op == ClientRequest::Op::kSubscribe) {
      for (const auto& [subscription, channel] : request.subscriptions) {
        if (channels_.count(channel) == 0) {
          problems.push_back("subscribe: no channel " + std::to_string(channel));
        } else if (!subscriptions.emplace(subscription, channel).second) {
          problems.push_back("subscribe: subscription id " + std::to_string(subscription) + " is already in use");
        }
      }
    } else {
      for (const uint32_t subscription : request.subscription_ids) {
        if (subscriptions.erase(subscription) == 0) {
          problems.push_back("unsubscribe: no subscription " + std::to_string(subscription));
        }
      }
    }
  }
  for (const std::string& problem : problems) server_.send_text(id, status(StatusLevel::kError, problem));
}

void FoxgloveServer::on_close(ConnectionId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  clients_.erase(id);
}

}  // namespace flisp::monitor_web::foxglove

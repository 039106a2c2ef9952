// The Foxglove WebSocket protocol, version 1 (subprotocol
// "foxglove.websocket.v1", github foxglove/ws-protocol docs/spec.md): the
// server's JSON and binary messages, and the client requests this server
// takes (subscribe, unsubscribe).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flisp::monitor_web::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

struct Channel {
  uint32_t id = 0;
  std::string topic;
  std::string encoding;         ///< "protobuf"
  std::string schema_name;      ///< e.g. "foxglove.PointCloud"
  std::string schema;           ///< protobuf: base64 of a FileDescriptorSet
  std::string schema_encoding;  ///< "protobuf" (optional in the spec, sent when set)
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id);
std::string advertise(const std::vector<Channel>& channels);
std::string unadvertise(const std::vector<uint32_t>& channel_ids);
std::string status(StatusLevel level, const std::string& message);

/// The binary messageData frame: opcode 0x01, subscription id (uint32 LE),
/// receive timestamp (uint64 LE, ns), the message's bytes.
std::string message_data(uint32_t subscription_id, uint64_t receive_time_ns, std::string_view payload);

struct ClientRequest {
  enum class Op { kSubscribe, kUnsubscribe };
  Op op = Op::kSubscribe;
  std::vector<std::pair<uint32_t, uint32_t>> subscriptions;  ///< subscribe: (subscription id, channel id)
  std::vector<uint32_t> subscription_ids;                     ///< unsubscribe
};

/// Parses a client's text message. std::invalid_argument naming what is
/// wrong: not JSON, no "op", an op this server does not support, a missing or
/// non-integer id.
ClientRequest parse_client_request(const std::string& text);

}  // namespace flisp::monitor_web::foxglove

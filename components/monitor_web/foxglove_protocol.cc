#include "components/monitor_web/foxglove_protocol.h"

#include <cmath>
#include <stdexcept>

#include "components/monitor_web/json_text.h"
#include "core/json_reader.h"

namespace flisp::monitor_web::foxglove {
namespace {

template <class T, class F>
std::string json_array(const std::vector<T>& items, F&& render) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + render(items[i]);
  return out + "]";
}

uint32_t id_of(const core::JsonNode& node, const std::string& key, const std::string& where) {
  const auto it = node.members.find(key);
  if (it == node.members.end()) throw std::invalid_argument(where + ": no \"" + key + "\"");
  const double v = it->second.number;
  if (it->second.kind != core::JsonNode::Kind::kNumber || v < 0 || v > 4294967295.0 || std::floor(v) != v) {
    throw std::invalid_argument(where + ": \"" + key + "\" is not an integer in [0, 2^32)");
  }
  return static_cast<uint32_t>(v);
}

const core::JsonNode& array_of(const core::JsonNode& doc, const std::string& key) {
  const auto it = doc.members.find(key);
  if (it == doc.members.end() || it->second.kind != core::JsonNode::Kind::kArray) {
    throw std::invalid_argument("\"" + key + "\" is missing or not an array");
  }
  return it->second;
}

}  // namespace

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id) {
  return "{\"op\":\"serverInfo\",\"name\":" + json_quote(name) +
         ",\"capabilities\":" + json_array(capabilities, [](const std::string& c) { return json_quote(c); }) +
         ",\"sessionId\":" + json_quote(session_id) + "}";
}

std::string advertise(const std::vector<Channel>& channels) {
  return "{\"op\":\"advertise\",\"channels\":" + json_array(channels, [](const Channel& c) {
           std::string out = "{\"id\":" + std::to_string(c.id) + ",\"topic\":" + json_quote(c.topic) +
                             ",\"encoding\":" + json_quote(c.encoding) + ",\"schemaName\":" + json_quote(c.schema_name) +
                             ",\"schema\":" + json_quote(c.schema);
           if (!c.schema_encoding.empty()) out += ",\"schemaEncoding\":" + json_quote(c.schema_encoding);
           return out + "}";
         }) + "}";
}

std::string unadvertise(const std::vector<uint32_t>& channel_ids) {
  return "{\"op\":\"unadvertise\",\"channelIds\":" +
         json_array(channel_ids, [](uint32_t id) { return std::to_string(id); }) + "}";
}

std::string status(StatusLevel level, const std::string& message) {
  return "{\"op\":\"status\",\"level\":" + std::to_string(static_cast<int>(level)) +
         ",\"message\":" + json_quote(message) + "}";
}

std::string message_data(uint32_t subscription_id, uint64_t receive_time_ns, std::string_view payload) {
  std::string out;
  out.reserve(13 + payload.size());
  out += static_cast<char>(0x01);
  for (int i = 0; i < 4; ++i) out += static_cast<char>((subscription_id >> (8 * i)) & 0xFF);
  for (int i = 0; i < 8; ++i) out += static_cast<char>((receive_time_ns >> (8 * i)) & 0xFF);
  out.append(payload);
  return out;
}

ClientRequest parse_client_request(const std::string& text) {
  core::JsonNode doc;
  try {
    doc = core::parse_json(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  if (doc.kind != core::JsonNode::Kind::kObject) throw std::invalid_argument("not a JSON object");
  const auto op = doc.members.find("op");
  if (op == doc.members.end() || op->second.kind != core::JsonNode::Kind::kString) {
    throw std::invalid_argument("no \"op\" string");
  }
  ClientRequest request;
  if (op->second.text == "subscribe") {
    const core::JsonNode& list = array_of(doc, "subscriptions");
    for (std::size_t i = 0; i < list.elements.size(); ++i) {
      const std::string where = "subscriptions[" + std::to_string(i) + "]";
      if (list.elements[i].kind != core::JsonNode::Kind::kObject) throw std::invalid_argument(where + " is not an object");
      request.subscriptions.emplace_back(id_of(list.elements[i], "id", where), id_of(list.elements[i], "channelId", where));
    }
    return request;
  }
  if (op->second.text == "unsubscribe") {
    request.op = ClientRequest::Op::kUnsubscribe;
    const core::JsonNode& list = array_of(doc, "subscriptionIds");
    for (std::size_t i = 0; i < list.elements.size(); ++i) {
      core::JsonNode wrapper;
      wrapper.members["id"] = list.elements[i];
      request.subscription_ids.push_back(id_of(wrapper, "id", "subscriptionIds[" + std::to_string(i) + "]"));
    }
    return request;
  }
  throw std::invalid_argument("op \"" + op->second.text + "\" is not supported by this server (subscribe, unsubscribe)");
}

}  // namespace flisp::monitor_web::foxglove

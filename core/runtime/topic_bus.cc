#include "core/runtime/topic_bus.h"

#include <algorithm>

namespace flisp::core::runtime {

struct Channel {
  std::string topic;
  const TypeInfo* type = nullptr;
  std::string first_owner;
  QoS publish_qos;
  QoS subscribe_qos;
  bool has_publishers = false;
  bool counted = true;  // in lock-step accounting
  // Lock-step component data: the clock that times publications and the gate
  // that holds deliveries until their step (null otherwise).
  const Clock* clock = nullptr;
  StepGate* gate = nullptr;
  std::vector<std::function<void(const ErasedMessage&)>> subscribers;
  std::unique_ptr<DdsWriter> writer;
  std::unique_ptr<DdsReader> reader;
  std::atomic<uint64_t>* samples_sent = nullptr;
  std::atomic<uint64_t>* samples_received = nullptr;
  // Guards writer/reader against disconnect() while publishing.
  mutable std::mutex dds_mutex;

  void deliver_locally(const ErasedMessage& message) const {
    for (const auto& subscriber : subscribers) subscriber(message);
  }
};

namespace {
QoS merge(const QoS& a, const QoS& b) {
  QoS merged = a;
  if (b.reliability == Reliability::kReliable) merged.reliability = Reliability::kReliable;
  if (b.durability == Durability::kTransientLocal) merged.durability = Durability::kTransientLocal;
  merged.depth = std::max(a.depth, b.depth);
  return merged;
}

std::string route_text(uint32_t local, const std::vector<RemoteEndpoint>& remote,
                       bool shared_memory) {
  std::vector<std::string> parts;
  if (local > 0) parts.emplace_back("in-process");
  const bool any_shm = std::any_of(remote.begin(), remote.end(),
                                   [&](const RemoteEndpoint& e) { return e.same_host && shared_memory; });
  const bool any_udp = std::any_of(remote.begin(), remote.end(),
                                   [&](const RemoteEndpoint& e) { return !(e.same_host && shared_memory); });
  if (any_shm) parts.emplace_back("shm");
  if (any_udp) parts.emplace_back("udp");
  if (parts.empty()) return "none";
  std::string text = parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) text += "+" + parts[i];
  return text;
}
}  // namespace

void TopicPublisher::publish(const ErasedMessage& message) {
  published_.fetch_add(1, std::memory_order_relaxed);
  Channel* channel = channel_;
  const TimeNs published_at = channel->clock != nullptr ? channel->clock->now() : 0;
  if (channel->gate != nullptr) {
    channel->gate->pass(published_at, [channel, message] { channel->deliver_locally(message); });
  } else {
    channel->deliver_locally(message);
  }
  std::lock_guard<std::mutex> lock(channel->dds_mutex);
  if (channel->writer == nullptr) return;
  // Nobody in another process: no serialisation.
  if (channel->writer->matched_reader_count() == 0) return;
  // Only the deployment's processes acknowledge what they receive: a tool's
  // reader (flisp topic echo/hz) counted here would hold the lock-step barrier
  // until every later step was forced.
  const std::size_t peers = channel->writer->matched_peer_reader_count();
  if (channel->gate != nullptr) {
    channel->writer->write_at(message.get(), published_at);
  } else {
    channel->writer->write(message.get());
  }
  if (channel->counted) channel->samples_sent->fetch_add(peers);
}

PortRoute TopicPublisher::route(bool shared_memory) const {
  std::lock_guard<std::mutex> lock(channel_->dds_mutex);
  const auto remote =
      channel_->writer ? channel_->writer->matched_readers() : std::vector<RemoteEndpoint>{};
  const auto local = static_cast<uint32_t>(channel_->subscribers.size());
  return {local, static_cast<uint32_t>(remote.size()), route_text(local, remote, shared_memory)};
}

PortRoute TopicSubscription::route(bool shared_memory) const {
  std::lock_guard<std::mutex> lock(channel_->dds_mutex);
  const auto remote =
      channel_->reader ? channel_->reader->matched_writers() : std::vector<RemoteEndpoint>{};
  const uint32_t local = channel_->has_publishers ? 1 : 0;
  return {local, static_cast<uint32_t>(remote.size()), route_text(local, remote, shared_memory)};
}

TopicBus::TopicBus(DdsDomain& dds) : dds_(dds) {}

TopicBus::~TopicBus() { disconnect(); }

Channel& TopicBus::channel(const std::string& topic, const TypeInfo& type,
                           const std::string& owner) {
  if (connected_) {
    throw std::logic_error("topic '" + topic + "' registered after the bus was connected");
  }
  auto& slot = channels_[topic];
  if (!slot) {
    slot = std::make_unique<Channel>();
    slot->topic = topic;
    slot->type = &type;
    slot->first_owner = owner;
    slot->samples_sent = &samples_sent_;
    slot->samples_received = &samples_received_;
  } else if (slot->type->dds_type_name != type.dds_type_name) {
    throw ConfigError({}, "topic '" + topic + "': " + owner + " uses type " + type.dds_type_name +
                              " but " + slot->first_owner + " uses " +
                              slot->type->dds_type_name + "; one topic carries one type");
  }
  return *slot;
}

TopicPublisher& TopicBus::add_publisher(const std::string& topic, const TypeInfo& type,
                                        const QoS& qos, const std::string& owner) {
  Channel& ch = channel(topic, type, owner);
  ch.publish_qos = ch.has_publishers ? merge(ch.publish_qos, qos) : qos;
  ch.has_publishers = true;
  publishers_.push_back(std::make_unique<TopicPublisher>());
  publishers_.back()->channel_ = &ch;
  return *publishers_.back();
}

TopicSubscription& TopicBus::add_subscriber(const std::string& topic, const TypeInfo& type,
                                            const QoS& qos, const std::string& owner,
                                            std::function<void(const ErasedMessage&)> deliver) {
  Channel& ch = channel(topic, type, owner);
  ch.subscribe_qos = ch.subscribers.empty() ? qos : merge(ch.subscribe_qos, qos);
  ch.subscribers.push_back(std::move(deliver));
  subscriptions_.push_back(std::make_unique<TopicSubscription>());
  subscriptions_.back()->channel_ = &ch;
  return *subscriptions_.back();
}

void TopicBus::exclude_from_accounting(const std::string& topic) {
  auto it = channels_.find(topic);
  if (it != channels_.end()) it->second->counted = false;
}

void TopicBus::set_lockstep(const Clock& clock) { lockstep_clock_ = &clock; }

void TopicBus::open_step(TimeNs now) { gate_.open(now); }

void TopicBus::connect() {
  connected_ = true;
  for (auto& [topic, ch] : channels_) {
    std::lock_guard<std::mutex> lock(ch->dds_mutex);
    if (lockstep_clock_ != nullptr && ch->counted) {
      ch->clock = lockstep_clock_;
      ch->gate = &gate_;
    }
    if (ch->has_publishers) {
      ch->writer = dds_.create_writer(topic, *ch->type, ch->publish_qos);
    } else if (!ch->subscribers.empty()) {
      Channel* raw = ch.get();
      ch->reader = dds_.create_reader(
          topic, *ch->type, ch->subscribe_qos,
          [raw](const ErasedMessage& message, const SampleSource& source) {
            // Counted once queued: a process that acknowledges a step with
            // this count has handled the sample (Process's clock loop).
            const auto deliver = [raw, message] {
              raw->deliver_locally(message);
              if (raw->counted) raw->samples_received->fetch_add(1);
            };
            // Only the deployment's own processes time their samples by the
            // simulated clock; another writer's (a driver, a tool) go straight on.
            if (raw->gate != nullptr && source.from_peer) {
              raw->gate->pass(source.source_time_ns, deliver);
            } else {
              deliver();
            }
          });
    }
  }
}

void TopicBus::disconnect() {
  for (auto& [topic, ch] : channels_) {
    std::lock_guard<std::mutex> lock(ch->dds_mutex);
    ch->writer.reset();
    ch->reader.reset();
  }
}

}  // namespace flisp::core::runtime

#include "core/runtime/topic_inspector.h"

#include <unistd.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/runtime/framework_topics.h"
#include "flisp/msg/health.h"

namespace flisp::core::runtime {

// Two participants: `dds` discovers and reads any topic as serialized bytes;
// `health_dds` reads flisp/health typed. One participant cannot carry a type
// both ways (DdsDomain refuses it), and `flisp topic echo flisp/health` must work.
// What the health reader's callback writes is declared first, so that it is
// destroyed last: the reader (and with it the callback) goes before it.
struct TopicInspector::Impl {
  mutable std::mutex health_mutex;
  std::map<std::string, msg::ComponentHealth> latest_health;  // by process/component
  std::unique_ptr<DdsDomain> dds;
  std::unique_ptr<DdsDomain> health_dds;
  std::unique_ptr<DdsReader> health_reader;
};

TopicInspector::TopicInspector(uint32_t domain_id, const TransportSpec& transport)
    : impl_(std::make_unique<Impl>()) {
  const std::string info = "host=;process=flisp-topic-tool;pid=" + std::to_string(getpid());
  impl_->dds = std::make_unique<DdsDomain>(domain_id, transport, "flisp-topic-tool", info);
  impl_->health_dds = std::make_unique<DdsDomain>(domain_id, transport, "flisp-topic-tool", info);
  const QoS health_qos{Reliability::kReliable, Durability::kTransientLocal, 64, WhenBusy::kQueue};
  impl_->health_reader = impl_->health_dds->create_reader(
      kHealthTopic, type_info<msg::ComponentHealth>(), health_qos,
      [impl = impl_.get()](const ErasedMessage& message) {
        const auto& health = *std::static_pointer_cast<const msg::ComponentHealth>(message);
        std::lock_guard<std::mutex> lock(impl->health_mutex);
        impl->latest_health[health.process() + "/" + health.component_name()] = health;
      });
}

TopicInspector::~TopicInspector() = default;

void TopicInspector::discover(std::chrono::milliseconds settle) {
  std::this_thread::sleep_for(settle);
}

std::vector<TopicSummary> TopicInspector::topics() const {
  // This tool's own endpoints (GUID prefixes of its participants) are left out.
  const std::string own = impl_->dds->participant_guid().substr(0, 35);
  const std::string own_health = impl_->health_dds->participant_guid().substr(0, 35);
  std::map<std::string, TopicSummary> by_name;
  for (const DiscoveredEndpoint& endpoint : impl_->dds->discovered_endpoints()) {
    if (endpoint.guid.rfind(own, 0) == 0 || endpoint.guid.rfind(own_health, 0) == 0) continue;
    TopicSummary& summary = by_name[endpoint.topic];
    summary.name = endpoint.topic;
    if (std::find(summary.dds_type_names.begin(), summary.dds_type_names.end(),
                  endpoint.dds_type_name) == summary.dds_type_names.end()) {
      summary.dds_type_names.push_back(endpoint.dds_type_name);
    }
    (endpoint.is_writer ? summary.writers : summary.readers).push_back(endpoint);
  }
  std::vector<TopicSummary> result;
  for (auto& [name, summary] : by_name) result.push_back(std::move(summary));
  return result;
}

TopicSummary TopicInspector::topic(const std::string& name) const {
  for (TopicSummary& summary : topics()) {
    if (summary.name == name) return summary;
  }
  return {};
}

std::vector<msg::ComponentHealth> TopicInspector::health() const {
  std::lock_guard<std::mutex> lock(impl_->health_mutex);
  std::vector<msg::ComponentHealth> result;
  for (const auto& [key, health] : impl_->latest_health) result.push_back(health);
  return result;
}

bool TopicInspector::wait_for_writer(const std::string& topic_name,
                                     std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (topic(topic_name).writers.empty()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

TopicInspector::Subscription TopicInspector::subscribe(
    const std::string& topic_name, std::function<void(SerializedSample&&)> on_sample) {
  const TopicSummary summary = topic(topic_name);
  if (summary.writers.empty()) {
    throw std::runtime_error("no writer on topic '" + topic_name +
                             "' yet; 'flisp topic list' shows the topics being published");
  }
  std::vector<std::string> writer_types;
  for (const auto& writer : summary.writers) {
    if (std::find(writer_types.begin(), writer_types.end(), writer.dds_type_name) ==
        writer_types.end()) {
      writer_types.push_back(writer.dds_type_name);
    }
  }
  if (writer_types.size() > 1) {
    throw std::runtime_error("writers of topic '" + topic_name + "' disagree on its type: " +
                             writer_types[0] + " and " + writer_types[1]);
  }
  const DiscoveredEndpoint& writer = summary.writers.front();
  // Reliable only when every writer is: a reliable reader would not match a
  // best-effort writer. Volatile: show what is published from now on.
  const bool all_reliable = std::all_of(summary.writers.begin(), summary.writers.end(),
                                        [](const DiscoveredEndpoint& w) { return w.reliable; });
  const QoS qos{all_reliable ? Reliability::kReliable : Reliability::kBestEffort,
                Durability::kVolatile, 8, WhenBusy::kQueue};
  Subscription subscription;
  subscription.dds_type_name = writer.dds_type_name;
  subscription.idl_text = writer.idl_text;
  subscription.reader =
      impl_->dds->create_serialized_reader(topic_name, writer.dds_type_name, qos, std::move(on_sample));
  return subscription;
}

}  // namespace flisp::core::runtime

// What `flisp topic` sees of a running deployment: the topics on a DDS domain,
// their writers and readers and which processes they belong to, the health
// each process reports, and the serialized samples of any topic.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/deployment.h"
#include "core/runtime/dds_domain.h"

namespace flisp::msg {
class ComponentHealth;
}

namespace flisp::core::runtime {

struct TopicSummary {
  std::string name;
  std::vector<std::string> dds_type_names;  ///< more than one means a clash
  std::vector<DiscoveredEndpoint> writers;
  std::vector<DiscoveredEndpoint> readers;
};

class TopicInspector {
 public:
  TopicInspector(uint32_t domain_id, const TransportSpec& transport);
  ~TopicInspector();

  /// Waits `settle` for discovery to find what is already running.
  void discover(std::chrono::milliseconds settle);
  /// Topics with at least one writer or reader (other than this tool's), sorted.
  std::vector<TopicSummary> topics() const;
  /// One topic, or nullopt-like empty name when nobody uses it.
  TopicSummary topic(const std::string& name) const;

  /// Latest health of every component, gathered since construction.
  std::vector<msg::ComponentHealth> health() const;

  /// Waits until a writer on `topic` is discovered; false on timeout.
  bool wait_for_writer(const std::string& topic, std::chrono::milliseconds timeout) const;

  /// Subscribes to `topic` as its writers advertise it (type and IDL from
  /// discovery); throws std::runtime_error when no writer is known or writers
  /// disagree on the type. `on_sample` runs on a DDS thread.
  struct Subscription {
    std::string dds_type_name;
    std::string idl_text;
    std::unique_ptr<DdsReader> reader;
  };
  Subscription subscribe(const std::string& topic, std::function<void(SerializedSample&&)> on_sample);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


}  // namespace flisp::core::runtime

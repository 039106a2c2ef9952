// The topics of one process. Publishers and subscribers register first; then
// connect() joins each subscriber to the publishers of its topic in the same
// process (shared pointers, no serialisation, no copy) and to other processes
// through Fast DDS: a DDS writer per published topic, written only while some
// other process reads it, and a DDS reader per topic that is read here but
// published elsewhere.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/step_gate.h"

namespace flisp::core::runtime {

/// How a port is connected, for health and `flisp topic info`.
struct PortRoute {
  uint32_t local_peers = 0;   ///< endpoints in this process
  uint32_t remote_peers = 0;  ///< matched DDS endpoints in other processes
  std::string route;          ///< "in-process", "shm", "udp", joined by "+", or "none"
};

class TopicPublisher : public OutputPortBackend {
 public:
  void publish(const ErasedMessage& message) override;
  uint64_t published() const { return published_; }
  PortRoute route(bool shared_memory) const;

 private:
  friend class TopicBus;
  struct Channel* channel_ = nullptr;
  std::atomic<uint64_t> published_{0};
};

class TopicSubscription {
 public:
  PortRoute route(bool shared_memory) const;

 private:
  friend class TopicBus;
  struct Channel* channel_ = nullptr;
};

class TopicBus {
 public:
  /// `dds` may outlive the bus; it must outlive disconnect().
  explicit TopicBus(DdsDomain& dds);
  ~TopicBus();

  /// Registration; throws ConfigError when a topic is registered with two types.
  TopicPublisher& add_publisher(const std::string& topic, const TypeInfo& type, const QoS& qos,
                                const std::string& owner);
  TopicSubscription& add_subscriber(const std::string& topic, const TypeInfo& type, const QoS& qos,
                                    const std::string& owner,
                                    std::function<void(const ErasedMessage&)> deliver);

  /// Lock-step mode, before connect(): component data is delivered in step
  /// order (step_gate.h). A sample is published at `clock`'s time, which goes
  /// with it to other processes as its DDS source timestamp.
  void set_lockstep(const Clock& clock);
  /// Lock-step: the timers of the tick at `now` are queued; delivers the
  /// samples of that step that waited for them.
  void open_step(TimeNs now);

  /// Creates the DDS writers and readers. After this, no more registrations.
  void connect();
  /// Deletes every DDS writer and reader; publishing becomes local only.
  void disconnect();

  /// Samples written to, and received from, other processes (lock-step
  /// accounting). A sample written counts once per matched reader in a process
  /// of the same deployment (DdsDomain's peers), never for tools' readers; one
  /// received counts once it is queued to its subscribers' executors.
  uint64_t samples_sent() const { return samples_sent_; }
  uint64_t samples_received() const { return samples_received_; }
  /// Topics whose samples neither count for lock-step accounting nor wait for
  /// their step: the framework's own health, log and clock topics (component
  /// data is all the rest).
  void exclude_from_accounting(const std::string& topic);

 private:
  Channel& channel(const std::string& topic, const TypeInfo& type, const std::string& owner);

  DdsDomain& dds_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
  std::vector<std::unique_ptr<TopicPublisher>> publishers_;
  std::vector<std::unique_ptr<TopicSubscription>> subscriptions_;
  std::atomic<uint64_t> samples_sent_{0};
  std::atomic<uint64_t> samples_received_{0};
  const Clock* lockstep_clock_ = nullptr;  // set in lock-step mode
  StepGate gate_;
  bool connected_ = false;
};

}  // namespace flisp::core::runtime

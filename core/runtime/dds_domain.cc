#include "core/runtime/dds_domain.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Guid.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/runtime/dds_settings.h"
#include "core/runtime/message_pool.h"
#include "core/runtime/serialized_type.h"

namespace flisp::core::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string to_text(const rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::string to_text(const dds::GenericDataQosPolicy& data) {
  return std::string(data.dataVec().begin(), data.dataVec().end());
}

TimeNs to_ns(const rtps::Time_t& time) {
  return static_cast<TimeNs>(time.seconds()) * 1000000000 + time.nanosec();
}

}  // namespace

struct DdsDomain::Impl : public dds::DomainParticipantListener {
  dds::DomainParticipant* participant = nullptr;
  bool shared_memory = true;  // transport setting; data sharing needs it too
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;

  // Topics are shared by the writers and readers of one process.
  struct TopicEntry {
    dds::Topic* topic = nullptr;
    int users = 0;
  };
  std::mutex topics_mutex;
  std::map<std::string, TopicEntry> topics;
  // A type name is registered once per participant, either as its generated
  // type support or as serialized bytes (tools); the flag says which.
  struct TypeEntry {
    dds::TypeSupport support;
    bool serialized;
  };
  std::map<std::string, TypeEntry> types;

  // Our participant's group: its name up to and including the last '/'
  // ("<deployment>/" for a process); empty when the name has no '/'.
  std::string peer_group;

  mutable std::mutex discovery_mutex;
  std::map<rtps::GUID_t, DiscoveredEndpoint> endpoints;
  std::map<rtps::GuidPrefix_t, std::pair<std::string, std::string>> participants;  // name, info
  std::atomic<uint64_t> participants_version{0};  // incremented after each change of `participants`
  std::set<std::string> used_topics;  // topics we read or write, for the hash check
  std::map<std::string, std::string> used_type_names;  // topic -> our DDS type name
  TypeMismatchHandler on_mismatch;

  // A participant of our group (discovery_mutex held).
  bool is_peer(const rtps::GuidPrefix_t& prefix) const {
    const auto it = participants.find(prefix);
    if (peer_group.empty() || it == participants.end()) return false;
    const std::string& name = it->second.first;
    return name.size() > peer_group.size() && name.compare(0, peer_group.size(), peer_group) == 0;
  }

  dds::Topic* acquire_topic(const std::string& name, const std::string& type_name, bool serialized,
                            const std::function<dds::TopicDataType*()>& make_type) {
    std::lock_guard<std::mutex> lock(topics_mutex);
    const auto registered = types.find(type_name);
    if (registered == types.end()) {
      dds::TypeSupport support(make_type());
      if (support.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("cannot register DDS type '" + type_name + "'");
      }
      types.emplace(type_name, TypeEntry{support, serialized});
    } else if (registered->second.serialized != serialized) {
      // The registered support would hand a serialized reader typed samples
      // (or the reverse): refuse rather than corrupt memory.
      throw std::logic_error("DDS type '" + type_name + "' is already used " +
                             (serialized ? "typed" : "as serialized bytes") +
                             " by this participant; reading it " +
                             (serialized ? "as serialized bytes" : "typed") +
                             " needs a participant of its own (topic '" + name + "')");
    }
    TopicEntry& entry = topics[name];
    if (entry.topic == nullptr) {
      entry.topic = participant->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
      if (entry.topic == nullptr) {
        topics.erase(name);
        throw std::runtime_error("cannot create DDS topic '" + name + "' of type '" + type_name +
                                 "' (another type on the same topic in this process?)");
      }
    }
    ++entry.users;
    {
      std::lock_guard<std::mutex> discovery_lock(discovery_mutex);
      used_type_names[name] = type_name;
    }
    return entry.topic;
  }

  void release_topic(const std::string& name) {
    std::lock_guard<std::mutex> lock(topics_mutex);
    auto it = topics.find(name);
    if (it == topics.end()) return;
    if (--it->second.users == 0) {
      participant->delete_topic(it->second.topic);
      topics.erase(it);
    }
  }

  void record_endpoint(const rtps::GUID_t& guid, DiscoveredEndpoint endpoint, bool removed) {
    std::string mismatch_ours;
    std::string remote_participant;
    {
      std::lock_guard<std::mutex> lock(discovery_mutex);
      if (removed) {
        endpoints.erase(guid);
        return;
      }
      auto participant_it = participants.find(guid.guidPrefix);
      if (participant_it != participants.end()) {
        endpoint.participant = participant_it->second.first;
        endpoint.participant_info = participant_it->second.second;
      }
      endpoint.same_host = guid.is_on_same_host_as(participant->guid());
      auto ours = used_type_names.find(endpoint.topic);
      if (ours != used_type_names.end() && ours->second != endpoint.dds_type_name &&
          split_dds_type_name(ours->second).idl_name ==
              split_dds_type_name(endpoint.dds_type_name).idl_name) {
        mismatch_ours = ours->second;
        remote_participant = endpoint.participant.empty() ? to_text(guid) : endpoint.participant;
      }
      endpoints[guid] = endpoint;
    }
    if (!mismatch_ours.empty()) {
      TypeMismatchHandler handler;
      {
        std::lock_guard<std::mutex> lock(discovery_mutex);
        handler = on_mismatch;
      }
      if (handler) handler(endpoint.topic, mismatch_ours, endpoint.dds_type_name, remote_participant);
    }
  }

  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(discovery_mutex);
    const auto prefix = info.info.m_guid.guidPrefix;
    if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
        info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
      participants.erase(prefix);
      ++participants_version;
      for (auto it = endpoints.begin(); it != endpoints.end();) {
        it = it->first.guidPrefix == prefix ? endpoints.erase(it) : std::next(it);
      }
      return;
    }
    participants[prefix] = {info.info.m_participantName.to_string(),
                            to_text(info.info.m_userData)};
    ++participants_version;
    for (auto& [guid, endpoint] : endpoints) {
      if (guid.guidPrefix == prefix) {
        endpoint.participant = participants[prefix].first;
        endpoint.participant_info = participants[prefix].second;
      }
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const auto& data = info.info;
    DiscoveredEndpoint endpoint;
    endpoint.topic = data.topicName().to_string();
    endpoint.dds_type_name = data.typeName().to_string();
    endpoint.is_writer = true;
    endpoint.guid = to_text(data.guid());
    endpoint.idl_text = to_text(data.m_qos.m_userData);
    endpoint.reliable = data.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
    endpoint.transient_local = data.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
    record_endpoint(data.guid(), endpoint,
                    info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }

  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    const auto& data = info.info;
    DiscoveredEndpoint endpoint;
    endpoint.topic = data.topicName().to_string();
    endpoint.dds_type_name = data.typeName().to_string();
    endpoint.is_writer = false;
    endpoint.guid = to_text(data.guid());
    endpoint.reliable = data.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
    endpoint.transient_local = data.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
    record_endpoint(data.guid(), endpoint,
                    info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }
};

namespace {

// Matched remote endpoints of one writer or reader, kept by its listener.
class MatchSet {
 public:
  explicit MatchSet(const DdsDomain::Impl& domain)
      : domain_(domain), own_guid_(domain.participant->guid()) {}
  void update(const dds::InstanceHandle_t& handle, int change) {
    const rtps::GUID_t guid = rtps::iHandle2GUID(handle);
    std::lock_guard<std::mutex> lock(mutex_);
    if (change > 0) {
      matched_.insert(guid);
    } else if (change < 0) {
      matched_.erase(guid);
    }
    count_ = matched_.size();
    ++version_;
  }
  std::vector<RemoteEndpoint> endpoints() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<RemoteEndpoint> result;
    for (const auto& guid : matched_) {
      result.push_back(RemoteEndpoint{to_text(guid), guid.is_on_same_host_as(own_guid_), ""});
    }
    return result;
  }
  std::size_t count() const { return count_.load(std::memory_order_relaxed); }
  // Matched endpoints in peer participants. Counted again only after a match
  // or a participant changed (the publish path calls this for every sample).
  std::size_t peer_count() const {
    const uint64_t participants = domain_.participants_version.load();
    std::lock_guard<std::mutex> lock(mutex_);
    if (peers_counted_at_ != std::make_pair(version_, participants)) {
      std::lock_guard<std::mutex> discovery_lock(domain_.discovery_mutex);
      peer_count_ = static_cast<std::size_t>(
          std::count_if(matched_.begin(), matched_.end(),
                        [&](const rtps::GUID_t& guid) { return domain_.is_peer(guid.guidPrefix); }));
      peers_counted_at_ = {version_, participants};
    }
    return peer_count_;
  }

 private:
  const DdsDomain::Impl& domain_;
  rtps::GUID_t own_guid_;
  mutable std::mutex mutex_;
  std::set<rtps::GUID_t> matched_;
  std::atomic<std::size_t> count_{0};  // matched_.size(), read without the lock
  uint64_t version_ = 1;               // of matched_
  mutable std::size_t peer_count_ = 0;
  mutable std::pair<uint64_t, uint64_t> peers_counted_at_{0, 0};  // (version_, participants)
};

class WriterListener : public dds::DataWriterListener {
 public:
  explicit WriterListener(MatchSet& matches) : matches_(matches) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& info) override {
    matches_.update(info.last_subscription_handle, info.current_count_change);
  }

 private:
  MatchSet& matches_;
};

class ReaderListener : public dds::DataReaderListener {
 public:
  ReaderListener(MatchSet& matches, std::function<void(dds::DataReader*)> on_data)
      : matches_(matches), on_data_(std::move(on_data)) {}
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& info) override {
    matches_.update(info.last_publication_handle, info.current_count_change);
  }
  void on_data_available(dds::DataReader* reader) override { on_data_(reader); }

 private:
  MatchSet& matches_;
  std::function<void(dds::DataReader*)> on_data_;
};

class Writer : public DdsWriter {
 public:
  Writer(DdsDomain::Impl& domain, const std::string& topic_name, dds::Topic* topic,
         const QoS& qos, const std::vector<uint8_t>& user_data)
      : domain_(domain),
        topic_name_(topic_name),
        matches_(domain),
        listener_(matches_) {
    dds::DataWriterQos dds_qos = writer_qos(qos, user_data);
    if (!domain.shared_memory) dds_qos.data_sharing().off();  // no shared memory at all
    writer_ = domain.publisher->create_datawriter(topic, dds_qos, &listener_,
                                                  dds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      domain.release_topic(topic_name);
      throw std::runtime_error("cannot create DDS writer on topic '" + topic_name + "'");
    }
  }
  ~Writer() override {
    domain_.publisher->delete_datawriter(writer_);
    domain_.release_topic(topic_name_);
  }
  void write(const void* message) override { writer_->write(const_cast<void*>(message)); }
  void write_at(const void* message, TimeNs source_time_ns) override {
    const eprosima::fastrtps::Time_t stamp(static_cast<int32_t>(source_time_ns / 1000000000),
                                           static_cast<uint32_t>(source_time_ns % 1000000000));
    writer_->write_w_timestamp(const_cast<void*>(message), dds::HANDLE_NIL, stamp);
  }
  void write_serialized(const std::vector<uint8_t>& bytes) override {
    SerializedSample sample{bytes, 0};
    writer_->write(&sample);
  }
  bool wait_for_acknowledgments(double timeout_s) override {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
           ReturnCode_t::RETCODE_OK;
  }
  std::vector<RemoteEndpoint> matched_readers() const override { return matches_.endpoints(); }
  std::size_t matched_reader_count() const override { return matches_.count(); }
  std::size_t matched_peer_reader_count() const override { return matches_.peer_count(); }

 private:
  DdsDomain::Impl& domain_;
  std::string topic_name_;
  MatchSet matches_;
  WriterListener listener_;
  dds::DataWriter* writer_ = nullptr;
};

class Reader : public DdsReader {
 public:
  Reader(DdsDomain::Impl& domain, const std::string& topic_name, dds::Topic* topic,
         const QoS& qos, std::function<void*()> create, std::function<void(void*)> destroy,
         std::function<void(void*, const dds::SampleInfo&)> deliver)
      : domain_(domain),
        topic_name_(topic_name),
        matches_(domain),
        listener_(matches_, [this](dds::DataReader* reader) { drain(reader); }),
        create_(std::move(create)),
        destroy_(std::move(destroy)),
        deliver_(std::move(deliver)) {
    dds::DataReaderQos dds_qos = reader_qos(qos);
    if (!domain.shared_memory) dds_qos.data_sharing().off();
    reader_ = domain.subscriber->create_datareader(
        topic, dds_qos, &listener_,
        dds::StatusMask::subscription_matched() << dds::StatusMask::data_available());
    if (reader_ == nullptr) {
      domain.release_topic(topic_name);
      throw std::runtime_error("cannot create DDS reader on topic '" + topic_name + "'");
    }
  }
  ~Reader() override {
    domain_.subscriber->delete_datareader(reader_);
    domain_.release_topic(topic_name_);
  }
  std::vector<RemoteEndpoint> matched_writers() const override { return matches_.endpoints(); }

 private:
  // Takes every available sample; ownership of each passes to deliver_.
  void drain(dds::DataReader* reader) {
    dds::SampleInfo info;
    void* data = create_();
    while (reader->take_next_sample(data, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      deliver_(data, info);
      data = create_();
    }
    destroy_(data);
  }

  DdsDomain::Impl& domain_;
  std::string topic_name_;
  MatchSet matches_;
  ReaderListener listener_;
  std::function<void*()> create_;
  std::function<void(void*)> destroy_;
  std::function<void(void*, const dds::SampleInfo&)> deliver_;
  dds::DataReader* reader_ = nullptr;
};

}  // namespace

DdsDomain::DdsDomain(uint32_t domain_id, const TransportSpec& transport,
                     const std::string& participant_name, const std::string& participant_info)
    : impl_(std::make_unique<Impl>()) {
  impl_->shared_memory = transport.shared_memory;
  const std::size_t slash = participant_name.rfind('/');
  impl_->peer_group = slash == std::string::npos ? "" : participant_name.substr(0, slash + 1);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // The listener is attached after the pointer is stored: discovery callbacks use it.
  impl_->participant = factory->create_participant(
      domain_id, participant_qos(transport, participant_name, participant_info), nullptr,
      dds::StatusMask::none());
  if (impl_->participant == nullptr) {
    throw std::runtime_error("cannot create DDS participant '" + participant_name +
                             "' on domain " + std::to_string(domain_id));
  }
  impl_->participant->set_listener(impl_.get(), dds::StatusMask::none());
  impl_->publisher = impl_->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
}

DdsDomain::~DdsDomain() {
  impl_->participant->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
}

std::unique_ptr<DdsWriter> DdsDomain::create_writer(const std::string& topic, const TypeInfo& type,
                                                    const QoS& qos) {
  dds::Topic* dds_topic = impl_->acquire_topic(topic, type.dds_type_name, false, type.make_type_support);
  const std::string idl(type.idl_text);
  return std::make_unique<Writer>(*impl_, topic, dds_topic, qos,
                                  std::vector<uint8_t>(idl.begin(), idl.end()));
}

std::unique_ptr<DdsReader> DdsDomain::create_reader(
    const std::string& topic, const TypeInfo& type, const QoS& qos,
    std::function<void(const ErasedMessage&)> on_message) {
  return create_reader(topic, type, qos,
                       [on_message = std::move(on_message)](const ErasedMessage& message,
                                                            const SampleSource&) {
                         on_message(message);
                       });
}

std::unique_ptr<DdsReader> DdsDomain::create_reader(
    const std::string& topic, const TypeInfo& type, const QoS& qos,
    std::function<void(const ErasedMessage&, const SampleSource&)> on_message) {
  dds::Topic* dds_topic = impl_->acquire_topic(topic, type.dds_type_name, false, type.make_type_support);
  // A few idle messages cover a handler that keeps the latest sample and a
  // short queue; beyond that, released messages are freed.
  constexpr std::size_t kIdleMessages = 4;
  auto pool = MessagePool::make(type.create_data, type.delete_data, kIdleMessages);
  Impl* domain = impl_.get();
  return std::make_unique<Reader>(
      *impl_, topic, dds_topic, qos, [pool] { return pool->acquire(); },
      [pool](void* data) { pool->release(data); },
      [domain, pool, on_message = std::move(on_message)](void* data, const dds::SampleInfo& info) {
        SampleSource source;
        source.source_time_ns = to_ns(info.source_timestamp);
        {
          std::lock_guard<std::mutex> lock(domain->discovery_mutex);
          source.from_peer = domain->is_peer(info.sample_identity.writer_guid().guidPrefix);
        }
        on_message(pool->share(data), source);
      });
}

std::unique_ptr<DdsWriter> DdsDomain::create_serialized_writer(const std::string& topic,
                                                               const std::string& dds_type_name,
                                                               const std::string& idl_text,
                                                               const QoS& qos) {
  dds::Topic* dds_topic = impl_->acquire_topic(
      topic, dds_type_name, true, [&] { return new SerializedTopicDataType(dds_type_name); });
  return std::make_unique<Writer>(*impl_, topic, dds_topic, qos,
                                  std::vector<uint8_t>(idl_text.begin(), idl_text.end()));
}

std::unique_ptr<DdsReader> DdsDomain::create_serialized_reader(
    const std::string& topic, const std::string& dds_type_name, const QoS& qos,
    std::function<void(SerializedSample&&)> on_sample) {
  dds::Topic* dds_topic = impl_->acquire_topic(
      topic, dds_type_name, true, [&] { return new SerializedTopicDataType(dds_type_name); });
  return std::make_unique<Reader>(
      *impl_, topic, dds_topic, qos, [] { return static_cast<void*>(new SerializedSample()); },
      [](void* data) { delete static_cast<SerializedSample*>(data); },
      [on_sample = std::move(on_sample)](void* data, const dds::SampleInfo& info) {
        std::unique_ptr<SerializedSample> sample(static_cast<SerializedSample*>(data));
        sample->source_time_ns = to_ns(info.source_timestamp);
        on_sample(std::move(*sample));
      });
}

std::vector<DiscoveredEndpoint> DdsDomain::discovered_endpoints() const {
  std::lock_guard<std::mutex> lock(impl_->discovery_mutex);
  std::vector<DiscoveredEndpoint> result;
  for (const auto& [guid, endpoint] : impl_->endpoints) result.push_back(endpoint);
  return result;
}

void DdsDomain::set_type_mismatch_handler(TypeMismatchHandler handler) {
  std::lock_guard<std::mutex> lock(impl_->discovery_mutex);
  impl_->on_mismatch = std::move(handler);
}

std::string DdsDomain::participant_guid() const { return to_text(impl_->participant->guid()); }

}  // namespace flisp::core::runtime

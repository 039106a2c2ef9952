// One process's DDS participant and the writers and readers made on it.
// Runtime-internal: the only header of ours that declares Fast DDS-backed
// classes, and it still includes no Fast DDS header (pimpl).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/deployment.h"

namespace flisp::core::runtime {

/// Serialized bytes of one sample as on the wire (4-byte CDR encapsulation
/// header included), with the writer's source timestamp.
struct SerializedSample {
  std::vector<uint8_t> bytes;
  TimeNs source_time_ns = 0;
};

/// Who wrote a sample a typed reader got, and when by the writer's clock.
struct SampleSource {
  TimeNs source_time_ns = 0;  ///< the writer's source timestamp
  bool from_peer = false;     ///< written by a participant of our group (DdsDomain)
};

/// One matched DDS endpoint on the other side of a writer or reader.
struct RemoteEndpoint {
  std::string guid;           ///< printable GUID
  bool same_host = false;     ///< same host id as this participant
  std::string participant;    ///< its participant name, "" until discovered
};

/// A discovered writer or reader anywhere on the domain (including ours).
struct DiscoveredEndpoint {
  std::string topic;
  std::string dds_type_name;
  bool is_writer = false;
  std::string guid;
  std::string participant;     ///< participant name
  std::string participant_info;///< participant user data ("host=..;process=..;pid=..")
  std::string idl_text;        ///< writers of ours advertise their IDL (user data)
  bool same_host = false;
  bool reliable = true;
  bool transient_local = false;
};

class DdsWriter {
 public:
  virtual ~DdsWriter() = default;
  /// Publishes a typed message (the generated C++ class of the writer's type).
  virtual void write(const void* message) = 0;
  /// The same with the source timestamp given (lock-step: the simulated time
  /// of the step that published it) instead of the system time.
  virtual void write_at(const void* message, TimeNs source_time_ns) = 0;
  /// Blocks until every matched reliable reader acknowledged what was written,
  /// or `timeout_s` passed; false on timeout (a process about to exit).
  virtual bool wait_for_acknowledgments(double timeout_s) = 0;
  /// Publishes serialized bytes (raw writers only).
  virtual void write_serialized(const std::vector<uint8_t>& bytes) = 0;
  /// Matched readers in other participants (processes).
  virtual std::vector<RemoteEndpoint> matched_readers() const = 0;
  /// Number of matched readers in other participants; cheap (publish path).
  virtual std::size_t matched_reader_count() const = 0;
  /// Number of those in peer participants (DdsDomain); cheap unless a match or
  /// a participant changed since the last call.
  virtual std::size_t matched_peer_reader_count() const = 0;
  bool has_matched_readers() const { return matched_reader_count() > 0; }
};

class DdsReader {
 public:
  virtual ~DdsReader() = default;
  virtual std::vector<RemoteEndpoint> matched_writers() const = 0;
};

/// Called when a writer on a topic we use has the same IDL type name but a
/// different hash (built from different IDL): they will not match.
using TypeMismatchHandler =
    std::function<void(const std::string& topic, const std::string& ours, const std::string& theirs,
                       const std::string& remote_participant)>;

/// Participant names are "<group>/<member>": a process of a deployment is
/// "<deployment>/<process>". Participants of our own group are our peers;
/// others (`flisp topic`'s "flisp-topic-tool", any program not of the
/// deployment) are not, and a participant whose name has no '/' has no peers.
class DdsDomain {
 public:
  /// Creates the participant. `participant_info` is advertised as user data.
  DdsDomain(uint32_t domain_id, const TransportSpec& transport, const std::string& participant_name,
            const std::string& participant_info);
  ~DdsDomain();
  DdsDomain(const DdsDomain&) = delete;
  DdsDomain& operator=(const DdsDomain&) = delete;

  /// A typed writer; messages are the generated C++ class of `type`.
  std::unique_ptr<DdsWriter> create_writer(const std::string& topic, const TypeInfo& type,
                                           const QoS& qos);
  /// A typed reader; `on_message` gets each sample (on a DDS thread).
  std::unique_ptr<DdsReader> create_reader(const std::string& topic, const TypeInfo& type,
                                           const QoS& qos,
                                           std::function<void(const ErasedMessage&)> on_message);
  /// The same, telling `on_message` who wrote each sample and when.
  std::unique_ptr<DdsReader> create_reader(
      const std::string& topic, const TypeInfo& type, const QoS& qos,
      std::function<void(const ErasedMessage&, const SampleSource&)> on_message);

  /// Writers and readers of serialized bytes for any type by its DDS type name,
  /// for tools built without that type (echo, record, replay).
  std::unique_ptr<DdsWriter> create_serialized_writer(const std::string& topic,
                                                      const std::string& dds_type_name,
                                                      const std::string& idl_text, const QoS& qos);
  std::unique_ptr<DdsReader> create_serialized_reader(
      const std::string& topic, const std::string& dds_type_name, const QoS& qos,
      std::function<void(SerializedSample&&)> on_sample);

  /// Everything discovered so far on the domain, ours included.
  std::vector<DiscoveredEndpoint> discovered_endpoints() const;
  void set_type_mismatch_handler(TypeMismatchHandler handler);

  std::string participant_guid() const;

  struct Impl;  // public only so that dds_domain.cc's writer and reader classes can name it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::core::runtime

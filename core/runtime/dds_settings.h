// Fast DDS QoS of the framework's participants, writers and readers, made from
// the deployment's TransportSpec and a port's QoS. Runtime-internal: this header
// includes Fast DDS and must stay out of component-facing headers.
//
// The numbers here were measured for 1 MiB flisp::msg::PointCloud at 10-20 Hz
// between two processes on one 2-core host: a 16 MiB shared-memory segment
// (the default 512 KiB one makes 1 MiB samples take ~11 ms; p50 ~0.7 ms with
// 16 MiB), 4 MiB UDP socket buffers (the 208 KiB default drops fragments or,
// RELIABLE, repairs them for ~22 ms), synchronous publishing (asynchronous was
// slower), and resource limits sized to the history depth. Data sharing (p50
// ~0.35-0.5 ms) engages only for bounded types; our PointCloud is unbounded.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "core/deployment.h"
#include "core/qos.h"

namespace flisp::core::runtime {

/// Highest participant index per host reached by unicast discovery: initial
/// peers are tried on the well-known ports of participants 0..this-1 on each
/// peer address (Fast DDS' default, 4, would leave a host's 5th process unseen
/// when multicast is off).
constexpr uint32_t kMaxParticipantsPerHost = 32;

/// Period of a reliable writer's heartbeat while it has unacknowledged samples
/// [s]. Fast DDS already sends a heartbeat after each sample; the periodic one
/// recovers when that heartbeat or a repair is lost. Below the 50 ms period of
/// a 20 Hz cloud, so the repair ends before the next sample replaces the lost
/// one in a depth-1 history (Fast DDS' default is 3 s). It runs only while
/// samples are unacknowledged, so it costs nothing on a healthy link.
constexpr double kHeartbeatPeriod_s = 0.025;

/// Extra reader history slots beyond `depth`: samples still being reassembled
/// from fragments (one per matched writer sending) and one being handed over.
constexpr int32_t kReaderExtraSamples = 8;

/// Extra writer payload slots beyond `depth` (Fast DDS' extra_samples, default
/// 1). With data sharing the reader reads the sample in the writer's pool, which
/// reuses the oldest free slot: with 1 extra slot a reader held up 180 ms lost
/// every held-up 20 Hz sample, silently even when RELIABLE; with 4 none was
/// lost. Costs (depth + this) x sample size of /dev/shm per bounded writer.
constexpr int32_t kWriterExtraSamples = 4;

/// "host=<host>;process=<process>;pid=<pid>", the participant user data tools
/// parse to show who is who.
std::string participant_user_data(const std::string& host, const std::string& process, int pid);

/// Participant QoS from the deployment's transport settings:
/// - shared memory (when `shared_memory`) with a `shm_segment_bytes` segment;
/// - UDPv4 (when `udp`) with `udp_buffer_bytes` send and receive socket buffers,
///   restricted to the `interfaces` addresses when some are listed;
/// - discovery: announcements go to `peers` (unicast, every participant index
///   below kMaxParticipantsPerHost) when peers are listed, else to the multicast
///   group; with `multicast_discovery` false nothing is sent or received by
///   multicast, so `peers` must list every host (127.0.0.1 for this one);
/// - no built-in transports; the participant is named `participant_name` and
///   advertises `user_data` (see participant_user_data()).
/// Throws std::invalid_argument naming the field when the settings cannot work:
/// no transport at all, an interface or peer that is not an IPv4 address, no
/// listed interface present on this host, udp_buffer_bytes below 64 KiB or
/// above this kernel's net.core.rmem_max/wmem_max (Linux would silently clamp
/// it), shm_segment_bytes below 64 KiB, multicast off without peers, or
/// peers/interfaces/multicast off without UDP (shared-memory-only discovery is
/// host-local multicast).
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const TransportSpec& transport,
                                                             const std::string& participant_name,
                                                             const std::string& user_data);

/// Fast DDS's security plugins (authentication PKI-DH, access control
/// Access-Permissions, cryptography AES-GCM-GMAC) with the files of
/// `security.identity` (the tools' identity when empty) in `security.dir`
/// (core/security/security_files.h). Throws std::invalid_argument naming the
/// missing file. participant_qos() calls it when `security.enabled`.
void add_security_properties(const SecuritySpec& security,
                             eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Writer QoS from a port's QoS: reliability, durability and KEEP_LAST `depth`
/// history (resource limits sized to the depth, so nothing preallocates the
/// default 100 samples, plus kWriterExtraSamples spare slots),
/// PREALLOCATED_WITH_REALLOC memory, synchronous publishing, a heartbeat every
/// kHeartbeatPeriod_s, data sharing automatic (it engages only for bounded,
/// unkeyed types between processes on one host, and never with DDS security),
/// and `user_data` advertised with the writer (the type's hash and IDL).
/// Throws std::invalid_argument when qos.depth is 0.
eprosima::fastdds::dds::DataWriterQos writer_qos(const QoS& qos,
                                                 const std::vector<uint8_t>& user_data);

/// Reader QoS from a port's QoS, matching writer_qos(): reliability, durability,
/// KEEP_LAST `depth` (plus kReaderExtraSamples for reassembly), the same memory
/// policy and data sharing automatic. Throws std::invalid_argument when
/// qos.depth is 0.
eprosima::fastdds::dds::DataReaderQos reader_qos(const QoS& qos);

}  // namespace flisp::core::runtime

#include "core/runtime/dds_settings.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/security/security_files.h"

namespace flisp::core::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Below this a socket buffer cannot hold one 65,500-byte RTPS datagram, and a
// shared-memory segment cannot hold one message: Fast DDS would refuse to start.
constexpr uint32_t kMinBufferBytes = 64u << 10;

bool is_ipv4(const std::string& text) {
  in_addr address{};
  return inet_pton(AF_INET, text.c_str(), &address) == 1;
}

// IPv4 addresses of this host's interfaces, loopback included.
std::vector<std::string> local_ipv4_addresses() {
  std::vector<std::string> result;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return result;
  for (const ifaddrs* it = list; it != nullptr; it = it->ifa_next) {
    if (it->ifa_addr == nullptr || it->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* address = reinterpret_cast<const sockaddr_in*>(it->ifa_addr);
    if (inet_ntop(AF_INET, &address->sin_addr, text, sizeof text) != nullptr) {
      result.emplace_back(text);
    }
  }
  freeifaddrs(list);
  return result;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "none" : text;
}

// A kernel limit from /proc/sys, or 0 when it cannot be read.
uint64_t read_sysctl(const char* path) {
  std::ifstream in(path);
  uint64_t value = 0;
  return (in >> value) ? value : 0;
}

void fail(const std::string& message) {
  throw std::invalid_argument("transport settings: " + message);
}

void check(const TransportSpec& transport) {
  if (!transport.shared_memory && !transport.udp) {
    fail("shared_memory and udp are both false: the participant would have no transport");
  }
  if (transport.shared_memory && transport.shm_segment_bytes < kMinBufferBytes) {
    fail("shm_segment_bytes " + std::to_string(transport.shm_segment_bytes) +
         " is below 65536; use at least 4x the largest sample (default 16 MiB)");
  }
  if (!transport.udp) {
    if (!transport.interfaces.empty() || !transport.peers.empty()) {
      fail("interfaces and peers are UDP settings but udp is false; remove them or enable udp");
    }
    if (!transport.multicast_discovery) {
      fail("udp is false and multicast_discovery is false: shared-memory discovery is "
           "host-local multicast; set multicast_discovery true or enable udp");
    }
    return;
  }
  for (const auto& address : transport.interfaces) {
    if (!is_ipv4(address)) {
      fail("interface '" + address +
           "' is not an IPv4 address (Fast DDS 2.9 filters interfaces by address, not name)");
    }
  }
  if (!transport.interfaces.empty()) {
    const auto local = local_ipv4_addresses();
    const bool any_local = std::any_of(
        transport.interfaces.begin(), transport.interfaces.end(), [&](const std::string& a) {
          return std::find(local.begin(), local.end(), a) != local.end();
        });
    if (!any_local) {
      fail("none of the interfaces (" + joined(transport.interfaces) +
           ") is an address of this host (" + joined(local) + ")");
    }
  }
  for (const auto& peer : transport.peers) {
    if (!is_ipv4(peer)) fail("peer '" + peer + "' is not an IPv4 address");
  }
  if (!transport.multicast_discovery && transport.peers.empty()) {
    fail("multicast_discovery is false and no peers are listed: nothing would be discovered; "
         "list the hosts' addresses in peers (127.0.0.1 for this host)");
  }
  if (transport.udp_buffer_bytes < kMinBufferBytes) {
    fail("udp_buffer_bytes " + std::to_string(transport.udp_buffer_bytes) +
         " is below 65536 (one datagram)");
  }
  for (const char* path : {"/proc/sys/net/core/rmem_max", "/proc/sys/net/core/wmem_max"}) {
    const uint64_t limit = read_sysctl(path);
    if (limit != 0 && transport.udp_buffer_bytes > limit) {
      fail("udp_buffer_bytes " + std::to_string(transport.udp_buffer_bytes) + " exceeds " +
           path + " = " + std::to_string(limit) +
           " on this host, which would silently clamp it; raise the limit (sysctl -w "
           "net.core.rmem_max=... net.core.wmem_max=...) or lower udp_buffer_mib");
    }
  }
}

rtps::Locator_t udpv4_locator(const std::string& address) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  locator.port = 0;  // 0: Fast DDS fills in the well-known ports of the domain
  rtps::IPLocator::setIPv4(locator, address);
  return locator;
}

std::vector<rtps::octet> octets(const std::vector<uint8_t>& bytes) {
  return std::vector<rtps::octet>(bytes.begin(), bytes.end());
}

// What writers and readers share: the port's QoS plus history sizing.
template <class EndpointQos>
void apply_port_qos(const QoS& qos, int32_t max_samples, EndpointQos& q) {
  if (qos.depth == 0) {
    throw std::invalid_argument("QoS depth 0 is not allowed (" + to_string(qos) +
                                "); use depth >= 1");
  }
  const auto depth = static_cast<int32_t>(qos.depth);
  q.reliability().kind = qos.reliability == Reliability::kReliable
                             ? dds::RELIABLE_RELIABILITY_QOS
                             : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = qos.durability == Durability::kTransientLocal
                            ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                            : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  // Our types are unkeyed: one instance. Preallocating `depth` samples rather
  // than the default 100 matters for bounded types, whose every sample is
  // preallocated at its maximum size.
  q.resource_limits().max_samples = max_samples;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = max_samples;
  q.resource_limits().allocated_samples = depth;
  // Bounded types are turned into PREALLOCATED by Fast DDS (required for data
  // sharing); unbounded ones grow each slot to the largest sample seen.
  q.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  q.data_sharing().automatic();
}

}  // namespace

std::string participant_user_data(const std::string& host, const std::string& process, int pid) {
  return "host=" + host + ";process=" + process + ";pid=" + std::to_string(pid);
}

namespace {

std::string file_uri(const std::string& path) { return "file://" + path; }

}  // namespace

void add_security_properties(const SecuritySpec& security, dds::DomainParticipantQos& qos) {
  const std::string identity = security.identity.empty() ? security::kToolIdentity : security.identity;
  const security::SecurityFiles files = security::security_files(security.dir, identity);
  if (const std::string missing = security::missing_security_file(files, identity); !missing.empty()) {
    throw std::invalid_argument(missing);
  }
  auto& properties = qos.properties().properties();
  const auto add = [&properties](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(files.ca_certificate));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(files.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(files.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(files.ca_certificate));
  add("dds.sec.access.builtin.Access-Permissions.governance", file_uri(files.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(files.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

dds::DomainParticipantQos participant_qos(const TransportSpec& transport,
                                          const std::string& participant_name,
                                          const std::string& user_data) {
  check(transport);
  dds::DomainParticipantQos qos;
  qos.name(participant_name);
  qos.user_data().data_vec(std::vector<rtps::octet>(user_data.begin(), user_data.end()));

  if (transport.security.enabled) add_security_properties(transport.security, qos);
  qos.transport().use_builtin_transports = false;
  if (transport.shared_memory) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(transport.shm_segment_bytes);
    qos.transport().user_transports.push_back(shm);
  }
  if (!transport.udp) return qos;  // discovery by shared-memory defaults

  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = transport.udp_buffer_bytes;
  udp->receiveBufferSize = transport.udp_buffer_bytes;
  udp->interfaceWhiteList = transport.interfaces;
  udp->maxInitialPeersRange = kMaxParticipantsPerHost;
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  for (const auto& peer : transport.peers) builtin.initialPeersList.push_back(udpv4_locator(peer));
  if (!transport.multicast_discovery) {
    // A unicast metatraffic locator on every allowed interface and no multicast
    // one: Fast DDS then neither joins nor sends to the multicast group.
    builtin.metatrafficUnicastLocatorList.push_back(udpv4_locator("0.0.0.0"));
    builtin.metatrafficMulticastLocatorList.clear();
  }
  return qos;
}

dds::DataWriterQos writer_qos(const QoS& qos, const std::vector<uint8_t>& user_data) {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  // KEEP_LAST writers replace their oldest sample when full, acknowledged or
  // not, so `depth` slots never stall a RELIABLE writer on a slow reader.
  apply_port_qos(qos, static_cast<int32_t>(qos.depth), q);
  q.resource_limits().extra_samples = kWriterExtraSamples;
  q.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(kHeartbeatPeriod_s);
  q.user_data().data_vec(octets(user_data));
  return q;
}

dds::DataReaderQos reader_qos(const QoS& qos) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  apply_port_qos(qos, static_cast<int32_t>(qos.depth) + kReaderExtraSamples, q);
  return q;
}

}  // namespace flisp::core::runtime

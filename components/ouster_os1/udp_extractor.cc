#include "components/ouster_os1/udp_extractor.h"

#include <algorithm>
#include <sstream>

namespace flisp::ouster {

namespace {

constexpr uint16_t kEtherTypeIpv4 = 0x0800;
constexpr uint16_t kEtherTypeVlan = 0x8100;
constexpr uint16_t kEtherTypeQinQ = 0x88A8;
constexpr uint8_t kProtocolUdp = 17;
constexpr std::size_t kMaxIpPayload = 65535 - 20;

uint16_t be16(const uint8_t* at) { return static_cast<uint16_t>(at[0] << 8 | at[1]); }
uint32_t be32(const uint8_t* at) {
  return static_cast<uint32_t>(at[0]) << 24 | static_cast<uint32_t>(at[1]) << 16 |
         static_cast<uint32_t>(at[2]) << 8 | at[3];
}

}  // namespace

std::string ExtractorStats::summary() const {
  std::ostringstream out;
  out << records << " records: " << datagrams << " UDP datagrams (" << reassembled
      << " reassembled from " << fragments << " fragments, " << incomplete_datagrams
      << " never complete), " << not_ipv4_udp << " not IPv4 UDP, " << cut_records
      << " cut by the snapshot length, " << malformed << " malformed";
  return out.str();
}

UdpExtractor::UdpExtractor(LinkType link, bool big_endian_file)
    : link_(link), big_endian_file_(big_endian_file) {}

std::optional<UdpDatagram> UdpExtractor::add(const PcapRecord& record) {
  ++stats_.records;
  const uint8_t* data = record.data.data();
  const std::size_t size = record.data.size();
  if (size < record.original_length) {
    ++stats_.cut_records;
    return std::nullopt;
  }
  std::size_t at = 0;
  uint16_t ether_type = kEtherTypeIpv4;
  switch (link_) {
    case LinkType::kEthernet:
      if (size < 14) break;
      ether_type = be16(data + 12);
      at = 14;
      while ((ether_type == kEtherTypeVlan || ether_type == kEtherTypeQinQ) && size >= at + 4) {
        ether_type = be16(data + at + 2);
        at += 4;
      }
      break;
    case LinkType::kLinuxSll:
      if (size < 16) break;
      ether_type = be16(data + 14);
      at = 16;
      break;
    case LinkType::kLinuxSll2:
      if (size < 20) break;
      ether_type = be16(data);
      at = 20;
      break;
    case LinkType::kNull: {
      if (size < 4) break;
      // The address family in the byte order of the machine that captured.
      const uint32_t le = static_cast<uint32_t>(data[0]) | static_cast<uint32_t>(data[1]) << 8 |
                          static_cast<uint32_t>(data[2]) << 16 |
                          static_cast<uint32_t>(data[3]) << 24;
      const uint32_t family = big_endian_file_ ? be32(data) : le;
      ether_type = family == 2 ? kEtherTypeIpv4 : 0;  // AF_INET
      at = 4;
      break;
    }
    case LinkType::kRaw:
    case LinkType::kIpv4:
      break;
  }
  if (at == 0 && link_ != LinkType::kRaw && link_ != LinkType::kIpv4) {
    ++stats_.malformed;  // shorter than its link header
    return std::nullopt;
  }
  if (ether_type != kEtherTypeIpv4 || size <= at || (data[at] >> 4) != 4) {
    ++stats_.not_ipv4_udp;
    return std::nullopt;
  }
  return ipv4(data + at, size - at, record);
}

std::optional<UdpDatagram> UdpExtractor::ipv4(const uint8_t* data, std::size_t size,
                                              const PcapRecord& record) {
  const std::size_t header = static_cast<std::size_t>(data[0] & 0x0F) * 4;
  if (size < 20 || header < 20 || header > size) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const std::size_t total = be16(data + 2);
  if (total < header || total > size) {  // shorter on the wire is link padding
    ++stats_.malformed;
    return std::nullopt;
  }
  const uint8_t protocol = data[9];
  if (protocol != kProtocolUdp) {
    ++stats_.not_ipv4_udp;
    return std::nullopt;
  }
  const uint32_t src = be32(data + 12);
  const uint32_t dst = be32(data + 16);
  const uint16_t flags_offset = be16(data + 6);
  const bool more_fragments = (flags_offset & 0x2000) != 0;
  const std::size_t fragment_offset = static_cast<std::size_t>(flags_offset & 0x1FFF) * 8;
  const uint8_t* payload = data + header;
  const std::size_t payload_size = total - header;
  if (!more_fragments && fragment_offset == 0) return udp(payload, payload_size, src, dst, record);

  ++stats_.fragments;
  if (fragment_offset + payload_size > kMaxIpPayload || (more_fragments && payload_size % 8 != 0)) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const Key key{src, dst, be16(data + 4), protocol};
  auto found = reassemblies_.find(key);
  if (found == reassemblies_.end()) {
    if (reassemblies_.size() >= kMaxReassemblies) {
      auto oldest = std::min_element(
          reassemblies_.begin(), reassemblies_.end(),
          [](const auto& a, const auto& b) { return a.second.order < b.second.order; });
      reassemblies_.erase(oldest);
      ++stats_.incomplete_datagrams;
    }
    found = reassemblies_.emplace(key, Reassembly{}).first;
    found->second.order = next_order_++;
  }
  Reassembly& r = found->second;
  const std::size_t end = fragment_offset + payload_size;
  if (r.payload.size() < end) r.payload.resize(end);
  std::copy(payload, payload + payload_size,
            r.payload.begin() + static_cast<std::ptrdiff_t>(fragment_offset));
  const std::size_t blocks = (end + 7) / 8;
  if (r.blocks.size() < blocks) r.blocks.resize(blocks, false);
  std::fill(r.blocks.begin() + static_cast<std::ptrdiff_t>(fragment_offset / 8),
            r.blocks.begin() + static_cast<std::ptrdiff_t>(blocks), true);
  if (!more_fragments) r.total = static_cast<int64_t>(end);
  if (r.total < 0 || static_cast<int64_t>(r.payload.size()) > r.total ||
      !std::all_of(r.blocks.begin(), r.blocks.end(), [](bool b) { return b; })) {
    // Not complete yet, or a fragment beyond the last one (inconsistent): wait
    // for more; an inconsistent datagram ends up evicted and counted.
    return std::nullopt;
  }
  const std::vector<uint8_t> whole = std::move(r.payload);
  reassemblies_.erase(found);
  ++stats_.reassembled;
  return udp(whole.data(), whole.size(), src, dst, record);
}

std::optional<UdpDatagram> UdpExtractor::udp(const uint8_t* data, std::size_t size, uint32_t src,
                                             uint32_t dst, const PcapRecord& record) {
  if (size < 8) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const std::size_t length = be16(data + 4);
  if (length < 8 || length > size) {
    ++stats_.malformed;
    return std::nullopt;
  }
  UdpDatagram datagram;
  datagram.timestamp_ns = record.timestamp_ns;
  datagram.record_offset = record.offset;
  datagram.source_ip = src;
  datagram.destination_ip = dst;
  datagram.source_port = be16(data);
  datagram.destination_port = be16(data + 2);
  datagram.payload.assign(data + 8, data + length);
  ++stats_.datagrams;
  return datagram;
}

void UdpExtractor::finish() {
  stats_.incomplete_datagrams += reassemblies_.size();
  reassemblies_.clear();
}

}  // namespace flisp::ouster

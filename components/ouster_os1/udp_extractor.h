// UDP datagrams from the link-layer frames of a capture (pcap_file.h):
// Ethernet (802.1Q tags skipped), Linux cooked v1/v2, raw IP and BSD loopback,
// then IPv4 and UDP. IPv4 fragments are reassembled: a LEGACY lidar packet
// (12608 bytes) crosses a 1500-byte MTU link as 9 fragments. Frames that are
// not IPv4 UDP are counted and skipped, as are cut (snapshot length) or
// malformed ones, and fragments whose datagram never completes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "components/ouster_os1/pcap_file.h"

namespace flisp::ouster {

struct UdpDatagram {
  int64_t timestamp_ns = 0;    ///< of the record that completed it
  uint64_t record_offset = 0;  ///< of that record in the file
  uint32_t source_ip = 0;      ///< host byte order
  uint32_t destination_ip = 0;
  uint16_t source_port = 0;
  uint16_t destination_port = 0;
  std::vector<uint8_t> payload;
};

struct ExtractorStats {
  uint64_t records = 0;
  uint64_t not_ipv4_udp = 0;          ///< other protocols (ARP, IPv6, TCP, ...)
  uint64_t cut_records = 0;           ///< shorter than on the wire (snapshot length): skipped
  uint64_t malformed = 0;             ///< impossible IPv4 or UDP headers: skipped
  uint64_t fragments = 0;             ///< IPv4 fragments seen
  uint64_t reassembled = 0;           ///< datagrams made of fragments
  uint64_t incomplete_datagrams = 0;  ///< fragments dropped: their datagram never completed
  uint64_t datagrams = 0;             ///< UDP datagrams handed on

  std::string summary() const;
};

class UdpExtractor {
 public:
  /// At most this many datagrams are reassembled at once; the oldest is dropped beyond.
  static constexpr std::size_t kMaxReassemblies = 64;

  explicit UdpExtractor(LinkType link, bool big_endian_file = false);

  /// The UDP datagram this record carries or completes, if any.
  std::optional<UdpDatagram> add(const PcapRecord& record);
  /// Counts the reassemblies still waiting as incomplete (end of the capture).
  void finish();

  const ExtractorStats& stats() const { return stats_; }

 private:
  struct Reassembly {
    uint64_t order = 0;            // when it started, for eviction
    std::vector<uint8_t> payload;  // IP payload (UDP header and data)
    std::vector<bool> blocks;      // 8-byte blocks received
    int64_t total = -1;            // payload length, once the last fragment came
  };
  using Key = std::tuple<uint32_t, uint32_t, uint16_t, uint8_t>;  // src, dst, id, protocol

  std::optional<UdpDatagram> ipv4(const uint8_t* data, std::size_t size, const PcapRecord& record);
  std::optional<UdpDatagram> udp(const uint8_t* data, std::size_t size, uint32_t src, uint32_t dst,
                                 const PcapRecord& record);

  LinkType link_;
  bool big_endian_file_;
  ExtractorStats stats_;
  std::map<Key, Reassembly> reassemblies_;
  uint64_t next_order_ = 0;
};

}  // namespace flisp::ouster

// Fuzz target for the pcap path: bytes -> PcapFile -> UdpExtractor (link
// layers, IPv4, fragments, UDP) -> FrameAssembler. Acceptable: a PcapError
// (naming the capture and an offset inside it) or datagrams; anything else
// (another exception, a crash, a hang, an offset beyond the input) aborts.
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "components/ouster_os1/frame_assembler.h"
#include "components/ouster_os1/pcap_file.h"
#include "components/ouster_os1/udp_extractor.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/ouster_os1/sim_scans.h"

namespace {

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int { kRefused, kRead };
int g_outcome = kRefused;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "ouster_pcap_fuzz: %s\n", what);
  std::abort();
}

void put32(std::string& out, uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

// A little-endian microsecond Ethernet capture of `payloads` to port 7502,
// each fragmented into IPv4 fragments of at most `mtu` bytes (0: whole).
std::string capture(const std::vector<std::vector<uint8_t>>& payloads, std::size_t mtu) {
  std::string out;
  put32(out, 0xa1b2c3d4u);
  out += std::string("\x02\x00\x04\x00", 4);
  put32(out, 0);
  put32(out, 0);
  put32(out, 262144);
  put32(out, 1);
  uint16_t ident = 1;
  for (const auto& payload : payloads) {
    std::string udp = {'\x9c', '\x40', '\x1d', '\x4e'};  // 40000 -> 7502
    const std::size_t udp_length = payload.size() + 8;
    udp += static_cast<char>(udp_length >> 8);
    udp += static_cast<char>(udp_length & 0xFF);
    udp += std::string(2, '\0');
    udp.append(reinterpret_cast<const char*>(payload.data()), payload.size());
    const std::size_t chunk = mtu == 0 ? udp.size() : (mtu - 20) / 8 * 8;
    for (std::size_t offset = 0; offset < udp.size(); offset += chunk) {
      const std::string part = udp.substr(offset, chunk);
      const bool more = offset + chunk < udp.size();
      const uint16_t flags = static_cast<uint16_t>((more ? 0x2000 : 0) | (offset / 8));
      const std::size_t total = 20 + part.size();
      std::string frame(12, '\x11');
      frame += std::string("\x08\x00", 2);
      frame += std::string("\x45\x00", 2);
      frame += static_cast<char>(total >> 8);
      frame += static_cast<char>(total & 0xFF);
      frame += static_cast<char>(ident >> 8);
      frame += static_cast<char>(ident & 0xFF);
      frame += static_cast<char>(flags >> 8);
      frame += static_cast<char>(flags & 0xFF);
      frame += std::string("\x40\x11\x00\x00\xc0\xa8\x01\x02\xc0\xa8\x01\x64", 12);
      frame += part;
      put32(out, 1700000000);
      put32(out, 0);
      put32(out, static_cast<uint32_t>(frame.size()));
      put32(out, static_cast<uint32_t>(frame.size()));
      out += frame;
    }
    ++ident;
  }
  return out;
}

// The seeds, made in code from the simulator's packets: a capture of three
// packets whole, the same fragmented at a 1500-byte MTU, and one of a runt.
std::vector<std::string> seeds() {
  auto packets = flisp::ouster::test::sim_packets(flisp::ouster::test::sim_scan(512, 5));
  packets.resize(3);
  return {capture(packets, 0), capture(packets, 1500), capture({std::vector<uint8_t>(48, 7)}, 0)};
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"ouster_pcap_fuzz_driver", "ouster_pcap_fuzz_crash.bin",
                                 {"refused with a PcapError", "read to the end"}, &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  g_outcome = kRefused;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  flisp::ouster::FrameAssembler assembler(512, [](const flisp::ouster::LidarScan&) {});
  try {
    flisp::ouster::PcapFile file(std::make_unique<std::istringstream>(bytes), "fuzz.pcap");
    flisp::ouster::UdpExtractor extractor(file.link_type(), file.big_endian());
    flisp::ouster::PcapRecord record;
    while (file.next(record)) {
      if (record.offset >= size) fail("a record beyond the input");
      if (const auto datagram = extractor.add(record)) {
        if (datagram->payload.size() > 65535) fail("a datagram larger than UDP allows");
        assembler.add_packet(datagram->payload.data(), datagram->payload.size());
      }
    }
    extractor.finish();
    g_outcome = kRead;
  } catch (const flisp::ouster::PcapError& error) {
    if (error.file() != "fuzz.pcap" || error.offset() > size)
      fail("an error with a wrong location");
  }
  assembler.flush();
  return 0;
}

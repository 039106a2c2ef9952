// Fuzz target for the LEGACY packet path: bytes -> datagrams -> FrameAssembler
// -> CloudProjector, as ouster/os1 runs it. The input is a sequence of
// datagrams, each a u16 length (little-endian) and that many bytes (cut at the
// end of the input). Acceptable: anything but a crash, a hang, an exception or
// an inconsistent frame (its cloud's size or counts disagree with its mode).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "components/ouster_os1/frame_assembler.h"
#include "components/ouster_os1/os1_cloud.h"
#include "components/sim_lidar/os1_packets.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/ouster_os1/sim_scans.h"

namespace {

constexpr int kColumns = 512;

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int { kNoFrame, kFrames };
int g_outcome = kNoFrame;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "ouster_packet_fuzz: %s\n", what);
  std::abort();
}

void append(std::string& input, const std::vector<uint8_t>& datagram) {
  const uint16_t size = static_cast<uint16_t>(datagram.size());
  input.append(reinterpret_cast<const char*>(&size), 2);
  input.append(reinterpret_cast<const char*>(datagram.data()), datagram.size());
}

// The seeds, made in code from the simulator's packets: a whole scan, the end
// of one and the start of the next, and packets out of order and a runt.
std::vector<std::string> seeds() {
  const auto packets = flisp::ouster::test::sim_packets(flisp::ouster::test::sim_scan(kColumns, 5));
  const auto next = flisp::ouster::test::sim_packets(flisp::ouster::test::sim_scan(kColumns, 6));
  std::string whole, two, reordered;
  for (const auto& p : packets) append(whole, p);
  for (std::size_t i = 28; i < packets.size(); ++i) append(two, packets[i]);
  for (std::size_t i = 0; i < 4; ++i) append(two, next[i]);
  for (std::size_t i = 0; i < 6; ++i) append(reordered, packets[(i * 5) % packets.size()]);
  append(reordered, std::vector<uint8_t>(48, 0));
  return {whole, two, reordered};
}

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"ouster_packets_fuzz_driver", "ouster_packets_fuzz_crash.bin",
                                 {"gave no frame", "gave frames"}, &g_outcome, seeds};
  return target;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const flisp::ouster::CloudProjector projector(flisp::ouster::BeamIntrinsics::os1_64_gen1(),
                                                       kColumns);
  int frames = 0;
  flisp::ouster::FrameAssembler assembler(kColumns, [&](const flisp::ouster::LidarScan& scan) {
    ++frames;
    if (scan.received < 1 || scan.received > kColumns)
      fail("a frame with an impossible column count");
    const flisp::msg::PointCloud cloud = projector.project(scan, "os_lidar");
    if (cloud.data().size() != std::size_t{48} * 64 * kColumns) fail("a cloud of the wrong size");
  });
  std::size_t at = 0;
  while (at + 2 <= size) {
    uint16_t length;
    std::memcpy(&length, data + at, 2);
    at += 2;
    const std::size_t n = std::min<std::size_t>(length, size - at);
    assembler.add_packet(data + at, n);
    at += n;
  }
  assembler.flush();
  if (assembler.stats().frames != static_cast<uint64_t>(frames)) fail("frames miscounted");
  g_outcome = frames > 0 ? kFrames : kNoFrame;
  return 0;
}

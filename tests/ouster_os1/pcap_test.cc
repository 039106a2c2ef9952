// The pcap reader against captures written by independent tools: Python's
// standard library (write_pcap.py: both byte orders, micro- and nanosecond
// stamps, Ethernet, Linux cooked v1 and v2, BSD loopback and raw IP, IPv4
// fragments of a 1500-byte MTU) and tcpdump capturing the simulator's UDP
// sender on loopback. The sweeps read back must give the simulator's own cloud. Malformed captures: errors naming
// the file and the byte offset, after the records before them were read.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "components/ouster_os1/frame_assembler.h"
#include "components/ouster_os1/os1_cloud.h"
#include "components/ouster_os1/pcap_file.h"
#include "components/ouster_os1/udp_extractor.h"
#include "components/sim_lidar/beam_intrinsics.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/udp_packet_sender.h"
#include "tests/ouster_os1/cloud_match.h"
#include "tests/ouster_os1/sim_scans.h"
#include "tests/support/tcpdump_capture.h"

namespace flisp::ouster::test {
namespace {

using namespace std::chrono_literals;

std::string temp_path(const std::string& name) {
  return "/tmp/flisp_ouster_" + std::to_string(::getpid()) + "_" + name;
}

std::string source_dir() {
  const char* dir = std::getenv("FLISP_SOURCE_DIR");
  return dir != nullptr ? dir : ".";
}

// Writes the datagrams (port, payload) with write_pcap.py; returns the pcap's path.
std::string python_pcap(const std::vector<std::pair<uint16_t, std::vector<uint8_t>>>& datagrams,
                        const std::string& options, const std::string& name) {
  const std::string input = temp_path(name + ".in");
  const std::string output = temp_path(name + ".pcap");
  {
    std::ofstream out(input, std::ios::binary);
    for (const auto& [port, payload] : datagrams) {
      const uint32_t length = static_cast<uint32_t>(payload.size());
      out.write(reinterpret_cast<const char*>(&port), 2);
      out.write(reinterpret_cast<const char*>(&length), 4);
      out.write(reinterpret_cast<const char*>(payload.data()), length);
    }
  }
  const std::string command = "/usr/bin/python3 " + source_dir() +
                              "/tests/ouster_os1/write_pcap.py " + input + " " + output + " " +
                              options;
  REQUIRE(std::system(command.c_str()) == 0);
  std::remove(input.c_str());
  return output;
}

struct ReadBack {
  std::vector<LidarScan> scans;
  ExtractorStats extractor;
  AssemblerStats assembler;
  int imu_datagrams = 0;
  std::string error;
};

ReadBack read_capture(const std::string& path, int columns, uint16_t lidar_port = 7502) {
  ReadBack back;
  PcapFile file(path);
  UdpExtractor extractor(file.link_type(), file.big_endian());
  FrameAssembler assembler(columns, [&](const LidarScan& scan) { back.scans.push_back(scan); });
  PcapRecord record;
  try {
    while (file.next(record)) {
      const auto datagram = extractor.add(record);
      if (!datagram) continue;
      if (datagram->destination_port == lidar_port) {
        assembler.add_packet(datagram->payload.data(), datagram->payload.size());
      } else if (datagram->destination_port == 7503) {
        ++back.imu_datagrams;
      }
    }
  } catch (const PcapError& e) {
    back.error = e.what();
  }
  extractor.finish();
  assembler.flush();
  back.extractor = extractor.stats();
  back.assembler = assembler.stats();
  return back;
}

msg::PointCloud sim_cloud(const sim::Os1Scan& scan) {
  return sim::to_point_cloud(
      scan, sim::BeamIntrinsics::os1_64_gen1().destagger_shifts(scan.columns), "os_lidar");
}

std::vector<std::pair<uint16_t, std::vector<uint8_t>>> with_port(
    const std::vector<std::vector<uint8_t>>& packets, uint16_t port) {
  std::vector<std::pair<uint16_t, std::vector<uint8_t>>> out;
  for (const auto& p : packets) out.emplace_back(port, p);
  return out;
}

TEST_CASE("captures in either byte order, either precision, either link, fragmented or not",
          "[ouster_os1]") {
  const sim::Os1Scan scan = sim_scan(512, 3);
  auto datagrams = with_port(sim_packets(scan), 7502);
  datagrams.insert(datagrams.begin() + 4, {7503, std::vector<uint8_t>(48, 0)});   // an IMU packet
  datagrams.insert(datagrams.begin() + 9, {9999, std::vector<uint8_t>(100, 1)});  // another port
  const CloudProjector projector(BeamIntrinsics::os1_64_gen1(), 512);
  for (const std::string options :
       {"le us ethernet 0", "be ns sll 0", "le ns ethernet 1500", "be us sll 1500",
        "le us sll2 0", "be ns sll2 1500", "le us null 0", "be us null 1500", "le ns raw 1500"}) {
    INFO(options);
    const std::string path = python_pcap(datagrams, options, "variant");
    const ReadBack back = read_capture(path, 512);
    CHECK(back.error == "");
    REQUIRE(back.scans.size() == 1);
    CHECK(back.scans[0].complete());
    CHECK(cloud_difference(projector.project(back.scans[0], "os_lidar"), sim_cloud(scan), 1e-4f) ==
          "");
    CHECK(back.imu_datagrams == 1);
    CHECK(back.extractor.datagrams == 34);
    CHECK(back.extractor.incomplete_datagrams == 0);
    const bool fragmented = options.find("1500") != std::string::npos;
    CHECK(back.extractor.reassembled ==
          (fragmented ? 32u : 0u));  // the 12608-byte ones: 9 fragments each
    CHECK(back.extractor.fragments == (fragmented ? 32u * 9 : 0u));
    PcapFile file(path);
    CHECK(file.nanosecond() == (options.find("ns") != std::string::npos));
    CHECK(file.big_endian() == (options.find("be") == 0));
    std::remove(path.c_str());
  }
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string open_error(const std::string& bytes) {
  const std::string path = temp_path("bad.pcap");
  write_bytes(path, bytes);
  std::string error = "no error";
  try {
    PcapFile file(path);
  } catch (const PcapError& e) {
    error = e.what();
  }
  std::remove(path.c_str());
  return error;
}

TEST_CASE("malformed captures are errors naming the file and the offset", "[ouster_os1]") {
  const sim::Os1Scan scan = sim_scan(512, 3);
  const std::string good_path =
      python_pcap(with_port(sim_packets(scan), 7502), "le us ethernet 1500", "good");
  const std::string good = file_bytes(good_path);
  std::remove(good_path.c_str());

  SECTION("cut in the middle of a record: what came before is read") {
    // Records are 9 fragments per packet; cut inside the 12th packet's fragments.
    const std::string path = temp_path("cut.pcap");
    const std::size_t cut = good.size() * 20 / 32 + 7;
    write_bytes(path, good.substr(0, cut));
    const ReadBack back = read_capture(path, 512);
    CHECK_THAT(back.error, Catch::StartsWith(path + ": byte "));
    CHECK_THAT(back.error, Catch::Contains("the capture ends mid-record"));
    CHECK(back.assembler.packets >= 19);  // the packets before the cut were handed on
    REQUIRE(back.scans.size() == 1);      // flushed: the incomplete sweep
    CHECK(back.scans[0].received >= 19 * 16);
    CHECK(back.extractor.incomplete_datagrams == 1);  // the packet whose fragments were cut
    std::remove(path.c_str());
  }
  SECTION("headers") {
    CHECK_THAT(open_error("abc"),
               Catch::Contains("byte 0: not a pcap file: shorter than its magic"));
    CHECK_THAT(open_error(std::string("\x0a\x0d\x0d\x0a", 4) + std::string(30, '\0')),
               Catch::Contains("byte 0: a pcapng file; only classic pcap is read"));
    CHECK_THAT(open_error("GIF89a" + std::string(30, '\0')),
               Catch::Contains("byte 0: not a pcap file: magic number 0x"));
    CHECK_THAT(open_error(good.substr(0, 10)),
               Catch::Contains("byte 10: the global header is truncated"));
    std::string version = good.substr(0, 24);
    version[4] = 3;
    CHECK_THAT(open_error(version), Catch::Contains("byte 4: pcap major version 3, expected 2"));
    std::string link = good.substr(0, 24);
    link[20] = 105;  // 802.11
    CHECK_THAT(open_error(link), Catch::Contains("byte 20: link type 105 is not read"));
    CHECK_THAT(open_error("/nonexistent"), Catch::Contains("byte 0"));
    try {
      PcapFile file("/nonexistent/capture.pcap");
      FAIL("opened");
    } catch (const PcapError& e) {
      CHECK(std::string(e.what()) ==
            "/nonexistent/capture.pcap: byte 0: cannot open the capture file");
    }
  }
  SECTION("an impossible record length") {
    std::string bad = good;
    const uint32_t huge = 0x7FFFFFFF;
    bad.replace(24 + 8, 4, reinterpret_cast<const char*>(&huge), 4);
    const std::string path = temp_path("huge.pcap");
    write_bytes(path, bad);
    const ReadBack back = read_capture(path, 512);
    CHECK(back.error == path +
                            ": byte 32: record of 2147483647 captured bytes (at most 262144 are "
                            "plausible): the file is corrupt");
    std::remove(path.c_str());
  }
}

TEST_CASE("tcpdump's capture of the simulator's UDP stream gives the simulator's clouds",
          "[ouster_os1]") {
  {
    INFO("this test needs tcpdump (Debian package tcpdump)");
    REQUIRE(std::system("command -v tcpdump > /dev/null") == 0);
  }
  const uint16_t port = 47502;
  const std::string path = temp_path("tcpdump.pcap");
  const sim::Os1Scan first = sim_scan(1024, 11, 2'000'000'000);
  const sim::Os1Scan second = sim_scan(1024, 12, 2'100'000'000);
  flisp::test::TcpdumpCapture tcpdump(path, "udp dst port " + std::to_string(port));
  if (!tcpdump.wait_listening(20s)) {
    tcpdump.stop();
    FAIL("tcpdump did not start capturing on lo (it needs root or CAP_NET_RAW)");
  }
  {
    sim::UdpPacketSender sender("127.0.0.1", port);
    sender.send(sim_packets(first), 0.1);
    std::this_thread::sleep_for(300ms);
    sender.send(sim_packets(second), 0.1);
    std::this_thread::sleep_for(300ms);
    CHECK(sender.sent() == 128);
  }
  std::this_thread::sleep_for(1s);
  REQUIRE(tcpdump.stop() == 0);
  const ReadBack back = read_capture(path, 1024, port);
  CHECK(back.error == "");
  REQUIRE(back.scans.size() == 2);
  const CloudProjector projector(BeamIntrinsics::os1_64_gen1(), 1024);
  CHECK(cloud_difference(projector.project(back.scans[0], "os_lidar"), sim_cloud(first), 1e-4f) ==
        "");
  CHECK(cloud_difference(projector.project(back.scans[1], "os_lidar"), sim_cloud(second), 1e-4f) ==
        "");
  CHECK(back.assembler.lost_packets == 0);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace flisp::ouster::test

// The assembler on damaged packet streams made from the simulator's packets:
// lost, duplicated, reordered, wrong-size, foreign-frame and invalid packets;
// and IMU packet conversion.
#include "components/ouster_os1/frame_assembler.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "components/ouster_os1/imu_packet.h"
#include "tests/ouster_os1/sim_scans.h"

namespace flisp::ouster::test {
namespace {

using Packets = std::vector<std::vector<uint8_t>>;

struct Run {
  std::vector<LidarScan> scans;
  AssemblerStats stats;
  std::vector<std::string> rejections;
};

Run assemble(int columns, const Packets& packets) {
  Run run;
  FrameAssembler assembler(columns, [&](const LidarScan& scan) { run.scans.push_back(scan); });
  for (const auto& p : packets) {
    if (auto why = assembler.add_packet(p.data(), p.size())) run.rejections.push_back(*why);
  }
  assembler.flush();
  run.stats = assembler.stats();
  return run;
}

// Three consecutive 512-column sweeps (frame ids 4, 5, 6), 32 packets each.
std::vector<Packets> three_sweeps() {
  std::vector<Packets> sweeps;
  for (uint64_t i = 4; i < 7; ++i)
    sweeps.push_back(sim_packets(sim_scan(512, i, 1'000'000'000 + i * 100'000'000)));
  return sweeps;
}

Packets concat(const std::vector<Packets>& sweeps) {
  Packets all;
  for (const auto& s : sweeps) all.insert(all.end(), s.begin(), s.end());
  return all;
}

TEST_CASE("whole sweeps complete at their last column, in order", "[ouster_os1]") {
  const Run run = assemble(512, concat(three_sweeps()));
  REQUIRE(run.scans.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(run.scans[i].frame_id == 4 + i);
    CHECK(run.scans[i].complete());
    CHECK(run.scans[i].start_ns() == static_cast<uint64_t>(1'000'000'000 + (4 + i) * 100'000'000));
  }
  CHECK(run.stats.packets == 96);
  CHECK(run.stats.frames == 3);
  CHECK(run.stats.lost_packets + run.stats.incomplete_frames + run.stats.duplicate_packets +
            run.stats.late_packets + run.stats.bad_size_packets ==
        0);
}

TEST_CASE("lost packets make an incomplete frame with the columns counted", "[ouster_os1]") {
  std::vector<Packets> sweeps = three_sweeps();
  const std::vector<uint8_t> first = sweeps[1][0];
  sweeps[1].erase(sweeps[1].begin() + 10, sweeps[1].begin() + 13);  // 3 packets of frame 5
  sweeps[1].erase(sweeps[1].begin());                               // and its measurement 0
  const Run run = assemble(512, concat(sweeps));
  REQUIRE(run.scans.size() == 3);
  const LidarScan& hurt = run.scans[1];
  CHECK_FALSE(hurt.complete());
  CHECK(hurt.missing() == 4 * 16);
  CHECK(run.stats.incomplete_frames == 1);
  CHECK(run.stats.missing_columns == 64);
  CHECK(run.stats.lost_packets == 4);
  // Measurement 0 is missing: its time is extrapolated from the others.
  uint64_t first_stamp;
  std::memcpy(&first_stamp, first.data(), 8);
  CHECK(hurt.start_ns() == Approx(static_cast<double>(first_stamp)).margin(2));
  CHECK(hurt.state[0] == ColumnState::kMissing);
  CHECK(hurt.state[16] == ColumnState::kValid);
}

TEST_CASE("a whole sweep lost counts its frame as skipped", "[ouster_os1]") {
  std::vector<Packets> sweeps = three_sweeps();
  sweeps.erase(sweeps.begin() + 1);
  const Run run = assemble(512, concat(sweeps));
  CHECK(run.scans.size() == 2);
  CHECK(run.stats.skipped_frames == 1);
  CHECK(run.stats.lost_packets == 32);
}

TEST_CASE("duplicated and reordered packets make the same frames", "[ouster_os1]") {
  std::vector<Packets> sweeps = three_sweeps();
  const Run clean = assemble(512, concat(sweeps));
  std::reverse(sweeps[0].begin(), sweeps[0].end());
  std::swap(sweeps[1][3], sweeps[1][20]);
  sweeps[2].insert(sweeps[2].begin() + 5, sweeps[2][2]);
  sweeps[2].pop_back();  // so the duplicate is not the last (the frame stays open for it)
  Packets all = concat(sweeps);
  all.push_back(sim_packets(sim_scan(512, 6, 1'600'000'000)).back());
  const Run run = assemble(512, all);
  REQUIRE(run.scans.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(run.scans[i].complete());
    CHECK(run.scans[i].pixels.size() == clean.scans[i].pixels.size());
    CHECK(std::memcmp(run.scans[i].pixels.data(), clean.scans[i].pixels.data(),
                      run.scans[i].pixels.size() * sizeof(LidarPixel)) == 0);
    CHECK(run.scans[i].timestamp_ns == clean.scans[i].timestamp_ns);
  }
  CHECK(run.stats.duplicate_packets == 1);
  CHECK(run.stats.incomplete_frames == 0);
}

TEST_CASE("a packet of a frame already handed on is late, not a new frame", "[ouster_os1]") {
  std::vector<Packets> sweeps = three_sweeps();
  const std::vector<uint8_t> straggler = sweeps[0].back();
  sweeps[0].pop_back();
  sweeps[1].insert(sweeps[1].begin() + 1, straggler);  // frame 4's last, after frame 5 began
  const Run run = assemble(512, concat(sweeps));
  REQUIRE(run.scans.size() == 3);
  CHECK_FALSE(run.scans[0].complete());
  CHECK(run.scans[1].complete());
  CHECK(run.stats.late_packets == 1);
  CHECK(run.stats.lost_packets == 1);
}

TEST_CASE("wrong-size packets and impossible columns are refused and counted", "[ouster_os1]") {
  Packets packets = sim_packets(sim_scan(512, 9));
  std::vector<uint8_t> short_packet(packets[0].begin(), packets[0].end() - 1);
  std::vector<uint8_t> long_packet = packets[0];
  long_packet.push_back(0);
  std::vector<uint8_t> bad_ids = packets[5];
  const uint16_t beyond = 600;  // >= 512 columns
  std::memcpy(bad_ids.data() + 8, &beyond, 2);
  const uint32_t bad_encoder = 90112;
  std::memcpy(bad_ids.data() + 788 + 12, &bad_encoder, 4);
  std::vector<uint8_t> invalid = packets[7];
  const uint32_t status_invalid = 0;
  std::memcpy(invalid.data() + 3 * 788 + 784, &status_invalid, 4);
  packets[5] = bad_ids;
  packets[7] = invalid;
  packets.insert(packets.begin() + 2, short_packet);
  packets.insert(packets.begin() + 3, long_packet);
  packets.insert(packets.begin() + 4, std::vector<uint8_t>{});
  const Run run = assemble(512, packets);
  CHECK(run.stats.bad_size_packets == 3);
  REQUIRE(run.rejections.size() == 3);
  CHECK(run.rejections[0] ==
        "12607-byte datagram on the lidar port: a LEGACY lidar packet has "
        "12608 bytes (16 columns of 788)");
  CHECK(run.stats.bad_columns == 2);
  CHECK(run.stats.invalid_columns == 1);
  REQUIRE(run.scans.size() == 1);
  CHECK(run.scans[0].missing() == 2);
  const int invalid_m = 7 * 16 + 3;
  CHECK(run.scans[0].state[invalid_m] == ColumnState::kInvalid);
  for (int b = 0; b < 64; ++b) CHECK(run.scans[0].at(b, invalid_m).range_mm == 0);
}

TEST_CASE("frame ids wrap at 65536 and a sensor restart is a jump, not lost frames",
          "[ouster_os1]") {
  Packets all = sim_packets(sim_scan(512, 65535));
  const Packets wrapped = sim_packets(sim_scan(512, 65536));  // frame id 0
  all.insert(all.end(), wrapped.begin(), wrapped.end());
  const Packets restart = sim_packets(sim_scan(512, 40000));
  all.insert(all.end(), restart.begin(), restart.end());
  const Run run = assemble(512, all);
  REQUIRE(run.scans.size() == 3);
  CHECK(run.scans[1].frame_id == 0);
  CHECK(run.stats.skipped_frames == 0);
  CHECK(run.stats.frame_id_jumps == 1);
  CHECK(run.stats.lost_packets == 0);
}

TEST_CASE("an assembler refuses a mode the OS1 does not have", "[ouster_os1]") {
  CHECK_THROWS_WITH(FrameAssembler(1000, nullptr), "columns 1000 is not one of 512, 1024, 2048");
}

TEST_CASE("IMU packets convert g to m/s^2 and deg/s to rad/s", "[ouster_os1]") {
  // Written field by field from the packet description (formats.md).
  std::vector<uint8_t> packet(48, 0);
  const uint64_t stamps[3] = {111, 222, 333};
  std::memcpy(packet.data(), stamps, sizeof stamps);
  const float values[6] = {0.5f, -1.0f, 1.0f, 90.0f, -180.0f, 1.0f};
  std::memcpy(packet.data() + 24, values, sizeof values);
  const auto sample = parse_imu_packet(packet.data(), packet.size());
  REQUIRE(sample);
  CHECK(sample->sys_ts_ns == 111);
  CHECK(sample->accel_ts_ns == 222);
  CHECK(sample->gyro_ts_ns == 333);
  CHECK(sample->acceleration_mps2[0] == Approx(0.5 * 9.80665));
  CHECK(sample->acceleration_mps2[1] == Approx(-9.80665));
  CHECK(sample->acceleration_mps2[2] == Approx(9.80665));
  CHECK(sample->angular_velocity_rps[0] == Approx(M_PI / 2));
  CHECK(sample->angular_velocity_rps[1] == Approx(-M_PI));
  CHECK(sample->angular_velocity_rps[2] == Approx(M_PI / 180));
  CHECK_FALSE(parse_imu_packet(packet.data(), 47));
  packet.push_back(0);
  CHECK_FALSE(parse_imu_packet(packet.data(), packet.size()));
}

}  // namespace
}  // namespace flisp::ouster::test

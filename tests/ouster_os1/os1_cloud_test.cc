// The driver's library against the simulator's own packet code: the cloud it
// assembles from the simulated sweep's LEGACY packets equals the organized
// cloud the simulator makes of the same sweep, in every mode.
#include "components/ouster_os1/os1_cloud.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "components/ouster_os1/frame_assembler.h"
#include "components/sim_lidar/beam_intrinsics.h"
#include "components/sim_lidar/os1_cloud.h"
#include "tests/ouster_os1/cloud_match.h"
#include "tests/ouster_os1/sim_scans.h"

namespace flisp::ouster::test {
namespace {

std::vector<LidarScan> assemble(int columns, const std::vector<std::vector<uint8_t>>& packets,
                                AssemblerStats* stats = nullptr) {
  std::vector<LidarScan> scans;
  FrameAssembler assembler(columns, [&](const LidarScan& scan) { scans.push_back(scan); });
  for (const auto& packet : packets)
    REQUIRE_FALSE(assembler.add_packet(packet.data(), packet.size()));
  assembler.flush();
  if (stats != nullptr) *stats = assembler.stats();
  return scans;
}

TEST_CASE("the Gen-1 design intrinsics are the simulator's", "[ouster_os1]") {
  const BeamIntrinsics ours = BeamIntrinsics::os1_64_gen1();
  const sim::BeamIntrinsics theirs = sim::BeamIntrinsics::os1_64_gen1();
  CHECK(ours.problem().empty());
  CHECK(ours.altitudes_deg == theirs.altitudes_deg);
  CHECK(ours.azimuth_offsets_deg == theirs.azimuth_offsets_deg);
  for (const int columns : {512, 1024, 2048}) {
    CHECK(ours.destagger_shifts(columns) == theirs.destagger_shifts(columns));
  }
}

TEST_CASE("the cloud from the simulator's packets is the simulator's cloud, in every mode",
          "[ouster_os1]") {
  for (const int columns : {512, 1024, 2048}) {
    INFO(columns << " columns");
    const sim::Os1Scan scan = sim_scan(columns, 7);
    const msg::PointCloud expected = sim::to_point_cloud(
        scan, sim::BeamIntrinsics::os1_64_gen1().destagger_shifts(columns), "os_lidar");
    AssemblerStats stats;
    const std::vector<LidarScan> scans = assemble(columns, sim_packets(scan), &stats);
    REQUIRE(scans.size() == 1);
    CHECK(scans[0].complete());
    CHECK(scans[0].frame_id == 7);
    CHECK(stats.frames == 1);
    CHECK(stats.incomplete_frames == 0);
    CHECK(stats.lost_packets == 0);
    const CloudProjector projector(BeamIntrinsics::os1_64_gen1(), columns);
    const msg::PointCloud cloud = projector.project(scans[0], "os_lidar");
    // The simulator rounds directions to float first: 1e-4 m covers that at 120 m.
    CHECK(cloud_difference(cloud, expected, 1e-4f) == "");
    CHECK(cloud.point_step() == 48);
    CHECK(cloud.row_step() == 48u * columns);
    CHECK_FALSE(cloud.is_dense());  // dropouts and the open tunnel ends
    CHECK(valid_points(cloud) > columns * 64 / 2);
  }
}

TEST_CASE("the beam origin offset moves points as Ouster's model says", "[ouster_os1]") {
  const sim::Os1Scan scan = sim_scan(1024, 1);
  const std::vector<LidarScan> scans = assemble(1024, sim_packets(scan));
  REQUIRE(scans.size() == 1);
  BeamIntrinsics offset = BeamIntrinsics::os1_64_gen1();
  offset.lidar_origin_to_beam_origin_mm = 12.163;
  const msg::PointCloud plain =
      CloudProjector(BeamIntrinsics::os1_64_gen1(), 1024).project(scans[0], "f");
  const msg::PointCloud moved = CloudProjector(offset, 1024).project(scans[0], "f");
  const double n = 0.012163;
  int checked = 0;
  for (uint32_t b = 0; b < 64; b += 7) {
    for (uint32_t c = 0; c < 1024; c += 13) {
      const uint8_t* p = plain.data().data() + (b * 1024 + c) * 48;
      const uint8_t* q = moved.data().data() + (b * 1024 + c) * 48;
      float pp[3], qq[3];
      std::memcpy(pp, p, sizeof pp);
      std::memcpy(qq, q, sizeof qq);
      if (!std::isfinite(pp[0])) continue;
      uint32_t range_mm;
      std::memcpy(&range_mm, p + 32, 4);
      // x = (r - n) d + n (cos theta_e, sin theta_e, 0): the point minus the
      // beam origin is (r - n) along the same direction, and z shrinks by n sin(phi).
      const double r = range_mm * 1e-3;
      const double d[3] = {pp[0] / r, pp[1] / r, pp[2] / r};
      const double origin_x = qq[0] - (r - n) * d[0];
      const double origin_y = qq[1] - (r - n) * d[1];
      CHECK(std::hypot(origin_x, origin_y) == Approx(n).margin(2e-5));
      CHECK(qq[2] == Approx((r - n) * d[2]).margin(2e-5));
      ++checked;
    }
  }
  CHECK(checked > 100);
}

}  // namespace
}  // namespace flisp::ouster::test

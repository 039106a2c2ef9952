// LEGACY packets of a simulated scan, field by field, and decoded back into
// the driver's points (with the 1.x client's direction table) to match the cloud.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_packets.h"
#include "tests/sim_lidar/cloud_reading.h"
#include "tests/sim_lidar/test_meshes.h"

namespace flisp::sim::test {
namespace {

constexpr int64_t kStart = 1'000'000'000'000;

Os1Scan scan_of(int columns, uint64_t index) {
  static const RayCaster caster(tube(6.5, -300.0, 300.0, 96));
  Os1Config config;
  config.columns = columns;
  config.dropout_probability = 0.05;
  VehicleMotion vehicle;
  vehicle.stamp_ns = kStart;
  vehicle.linear_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  return Os1Model(config).scan(caster, {}, vehicle, kStart, index);
}

TEST_CASE("LEGACY packets carry every column of the scan, field by field", "[sim_lidar]") {
  for (const int columns : {1024, 2048}) {
    const Os1Scan scan = scan_of(columns, 70000);  // frame id wraps at 65536
    const auto packets = to_legacy_packets(scan);
    REQUIRE(packets.size() == static_cast<std::size_t>(columns / 16));
    int m = 0;
    for (const auto& packet : packets) {
      REQUIRE(packet.size() == 12608u);
      for (const DecodedColumn& column : decode_legacy_packet(packet.data(), packet.size())) {
        INFO("columns " << columns << " measurement " << m);
        CHECK(column.measurement_id == m);
        CHECK(column.frame_id == 70000 - 65536);
        CHECK(column.encoder == static_cast<uint32_t>(m) * (90112u / columns));
        CHECK(column.timestamp_ns ==
              static_cast<uint64_t>(kStart) + scan.column_offset_ns[static_cast<std::size_t>(m)]);
        CHECK(column.status == 0xFFFFFFFFu);
        for (int b = 0; b < 64; ++b) {
          const Os1Return& pixel = scan.at(b, m);
          REQUIRE(column.range_mm[b] == pixel.range_mm);
          REQUIRE(column.reflectivity[b] == pixel.reflectivity);
          REQUIRE(column.signal[b] == pixel.signal);
          REQUIRE(column.near_ir[b] == pixel.near_ir);
          REQUIRE(column.unused[b] == 0);
        }
        ++m;
      }
    }
    CHECK(m == columns);
    // The last column's time: one column short of a full sweep.
    CHECK(scan.column_offset_ns.back() == std::llround(1e8 * (columns - 1) / columns));
  }
}

TEST_CASE("LEGACY packets decoded as the 1.x driver does give the published cloud", "[sim_lidar]") {
  const Os1Scan scan = scan_of(1024, 3);
  const BeamIntrinsics beams = BeamIntrinsics::os1_64_gen1();
  const auto shifts = beams.destagger_shifts(1024);
  const msg::PointCloud cloud = to_point_cloud(scan, shifts, "os_lidar");
  int valid = 0;
  for (const auto& packet : to_legacy_packets(scan)) {
    for (const DecodedColumn& column : decode_legacy_packet(packet.data(), packet.size())) {
      // Direction from the encoder count and the beam intrinsics (make_xyz_lut of the 1.x client).
      const double encoder = 2.0 * M_PI * column.encoder / 90112.0;
      for (uint32_t b = 0; b < 64; ++b) {
        const double h = encoder + beams.azimuth_offsets_deg[b] * M_PI / 180.0;
        const double altitude = beams.altitudes_deg[b] * M_PI / 180.0;
        const double r = column.range_mm[b] * 0.001;
        const uint32_t col = (column.measurement_id + 1024 - static_cast<uint32_t>(shifts[b])) % 1024;
        INFO("beam " << b << " measurement " << column.measurement_id);
        REQUIRE(field_at<uint32_t>(cloud, b, col, "range") == column.range_mm[b]);
        REQUIRE(field_at<uint32_t>(cloud, b, col, "t") == column.timestamp_ns - kStart);
        if (column.range_mm[b] == 0) {
          REQUIRE(std::isnan(field_at<float>(cloud, b, col, "x")));
          continue;
        }
        ++valid;
        REQUIRE(field_at<float>(cloud, b, col, "x") == Approx(r * std::cos(altitude) * std::cos(h)).margin(1e-4));
        REQUIRE(field_at<float>(cloud, b, col, "y") == Approx(-r * std::cos(altitude) * std::sin(h)).margin(1e-4));
        REQUIRE(field_at<float>(cloud, b, col, "z") == Approx(r * std::sin(altitude)).margin(1e-4));
        REQUIRE(field_at<float>(cloud, b, col, "intensity") == column.signal[b]);
        REQUIRE(field_at<uint16_t>(cloud, b, col, "reflectivity") == column.reflectivity[b]);
      }
    }
  }
  CHECK(valid > 50000);
}

TEST_CASE("LEGACY packets need 64 beams", "[sim_lidar]") {
  Os1Scan scan;
  scan.beams = 32;
  scan.columns = 1024;
  CHECK_THROWS_WITH(to_legacy_packets(scan), Catch::Contains("64 beams"));
}

}  // namespace
}  // namespace flisp::sim::test

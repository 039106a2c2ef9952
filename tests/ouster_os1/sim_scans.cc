#include "tests/ouster_os1/sim_scans.h"

#include "components/sim_lidar/os1_packets.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"

namespace flisp::ouster::test {

sim::Os1Scan sim_scan(int columns, uint64_t index, int64_t start_ns) {
  static const sim::World world = sim::parse_world(
      "name: ouster_test\n"
      "section: {shape: circular, diameter_m: 13}\n"
      "segments:\n"
      "  - {type: straight, length_m: 200}\n",
      "ouster_test.yaml");
  static const sim::RayCaster caster(sim::build_world_mesh(world));
  sim::Os1Config config;
  config.columns = columns;
  config.dropout_probability = 0.02;  // some no-returns inside the tunnel too
  config.mount.translation() = Eigen::Vector3d(0.0, 0.0, 1.1);
  const sim::Os1Model model(config);
  sim::VehicleMotion vehicle;
  vehicle.pose.translation() = Eigen::Vector3d(20.0, 0.5, 0.0);
  vehicle.stamp_ns = start_ns;
  vehicle.linear_mps = Eigen::Vector3d(1.0, 0.0, 0.0);
  return model.scan(caster, sim::DynamicScene{}, vehicle, start_ns, index);
}

std::vector<std::vector<uint8_t>> sim_packets(const sim::Os1Scan& scan) {
  return sim::to_legacy_packets(scan);
}

}  // namespace flisp::ouster::test

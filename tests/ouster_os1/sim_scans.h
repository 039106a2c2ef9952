// Sweeps of the simulated OS1-64 (components/sim_lidar) in a straight 13 m
// tunnel, with its noise and dropouts: the packets the driver is tested on
// and the organized cloud the simulator itself makes of the same sweep.
#pragma once

#include <cstdint>
#include <vector>

#include "components/sim_lidar/os1_model.h"

namespace flisp::ouster::test {

/// The sweep of `columns` columns numbered `index` (its frame id), starting at start_ns.
sim::Os1Scan sim_scan(int columns, uint64_t index, int64_t start_ns = 1'000'000'000);

/// Its LEGACY packets, in the order the sensor sends them.
std::vector<std::vector<uint8_t>> sim_packets(const sim::Os1Scan& scan);

}  // namespace flisp::ouster::test

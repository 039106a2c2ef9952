// A generated message as the bytes our DDS writers put on the wire: Fast CDR in
// the host's byte order with the 4-byte encapsulation header (DDS_CDR), exactly
// what the generated PubSubType::serialize writes into a payload
// (tests/rosbag/bag_source_test.cc compares the two).
#pragma once

#include <cstdint>
#include <vector>

#include "flisp/msg/imu.h"
#include "flisp/msg/point_cloud.h"

namespace flisp::rosbag {

std::vector<uint8_t> to_cdr(const msg::PointCloud& cloud);
std::vector<uint8_t> to_cdr(const msg::Imu& imu);

}  // namespace flisp::rosbag

// Recorded CDR back into generated messages (components/recording/replay/
// cdr_deserializer.h): the same message comes back; damaged bytes are refused
// with an error, never a crash (seeded random truncations and byte flips).
#include <catch2/catch.hpp>

#include <random>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/recording/replay/cdr_deserializer.h"
#include "flisp/msg/point_cloud.h"
#include "tests/recording/replay/recording_files.h"

namespace flisp::recording::replay::test {
namespace {

msg::PointCloud small_cloud() {
  msg::PointCloud cloud = cloud::make_xyzi_cloud(2, 8);
  for (uint32_t col = 0; col < 8; ++col) cloud::set_xyzi(cloud, 1, col, 1.0f * col, 2.0f, 3.0f, 4.0f);
  cloud.header().frame_id("os_lidar");
  cloud.header().seq(12);
  return cloud;
}

TEST_CASE("recorded bytes decode into the message that was serialized") {
  const msg::PointCloud cloud = small_cloud();
  const CdrDeserializer deserializer(core::type_info<msg::PointCloud>());
  const core::ErasedMessage decoded = deserializer.deserialize(to_cdr(cloud));
  CHECK(*std::static_pointer_cast<const msg::PointCloud>(decoded) == cloud);
}

TEST_CASE("damaged bytes are refused with an error naming the type") {
  const std::vector<uint8_t> bytes = to_cdr(small_cloud());
  const CdrDeserializer deserializer(core::type_info<msg::PointCloud>());
  CHECK_THROWS_WITH(deserializer.deserialize({0, 1}), Catch::Contains("2 recorded bytes do not decode as "
                                                                      "flisp::msg::PointCloud"));
  std::mt19937 random(7);
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<uint8_t> damaged = bytes;
    if (trial % 2 == 0) {
      damaged.resize(std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(random));
    } else {
      for (int flips = 0; flips < 4; ++flips) {
        damaged[std::uniform_int_distribution<std::size_t>(4, bytes.size() - 1)(random)] =
            static_cast<uint8_t>(random());
      }
    }
    try {
      deserializer.deserialize(damaged);
    } catch (const std::runtime_error& error) {
      CHECK_THAT(error.what(), Catch::Contains("do not decode as flisp::msg::PointCloud"));
      ++refused;
    }
  }
  CHECK(refused >= 1500);  // every truncation at least
}

}  // namespace
}  // namespace flisp::recording::replay::test

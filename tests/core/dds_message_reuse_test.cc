// A DDS reader deserialises into messages its handlers have let go of
// (message_pool.h): a small cloud taken into the message that held a large one
// must come out exactly as sent, and a message a handler still holds must never
// be reused. DDS domain 36.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <vector>

#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/type_info.h"
#include "flisp/msg/point_cloud.h"
#include "tests/support/child_process.h"
#include "tests/support/loopback_transport.h"

namespace flisp::core::runtime {
namespace {

using namespace std::chrono_literals;
using flisp::test::wait_until;

constexpr uint32_t kDomain = 36;

msg::PointCloud cloud_of(uint32_t points, const std::string& frame, uint8_t fill,
                         std::size_t field_count) {
  msg::PointCloud cloud;
  cloud.header().frame_id(frame);
  cloud.height(1);
  cloud.width(points);
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::size_t i = 0; i < field_count; ++i) {
    msg::PointField field;
    field.name(names[i]);
    field.offset(static_cast<uint32_t>(4 * i));
    field.datatype(msg::PointFieldType::POINT_FIELD_FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.point_step(static_cast<uint32_t>(4 * field_count));
  cloud.row_step(cloud.point_step() * points);
  cloud.data().assign(cloud.row_step(), fill);
  cloud.is_dense(true);
  return cloud;
}

}  // namespace

TEST_CASE("a DDS reader's reused messages carry exactly the sample taken into them", "[dds]") {
  DdsDomain writer_dds(kDomain, flisp::test::loopback_transport(), "reuse/writer", "process=writer");
  DdsDomain reader_dds(kDomain, flisp::test::loopback_transport(), "reuse/reader", "process=reader");
  const TypeInfo& type = type_info<msg::PointCloud>();
  QoS qos{Reliability::kReliable, Durability::kVolatile, 4, WhenBusy::kQueue};

  std::mutex mutex;
  std::vector<msg::PointCloud> copies;          // what each sample said when it arrived
  std::vector<MessagePtr<msg::PointCloud>> held;  // samples the "handler" keeps
  std::atomic<int> received{0};
  auto reader = reader_dds.create_reader("clouds", type, qos, [&](const ErasedMessage& m) {
    auto cloud = std::static_pointer_cast<const msg::PointCloud>(m);
    std::lock_guard<std::mutex> lock(mutex);
    copies.push_back(*cloud);
    if (cloud->header().frame_id() == "keep") held.push_back(cloud);
    ++received;
  });
  auto writer = writer_dds.create_writer("clouds", type, qos);
  REQUIRE(wait_until([&] { return writer->matched_reader_count() == 1; }, 30s));

  const std::vector<msg::PointCloud> sent = {
      cloud_of(50000, "a_long_frame_name_of_the_first_cloud", 0xAB, 4),
      cloud_of(3, "b", 0x01, 3),
      cloud_of(20000, "keep", 0x7F, 4),
      cloud_of(10, "c", 0x02, 1),
      cloud_of(0, "", 0x00, 0),
  };
  for (std::size_t i = 0; i < sent.size(); ++i) {
    writer->write(&sent[i]);
    // One at a time: each sample is taken after the previous one was let go.
    REQUIRE(wait_until([&] { return received == static_cast<int>(i + 1); }, 30s));
  }
  std::lock_guard<std::mutex> lock(mutex);
  REQUIRE(copies.size() == sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    INFO("sample " << i);
    CHECK(copies[i] == sent[i]);
  }
  // The message kept by the handler was not reused for the later samples.
  REQUIRE(held.size() == 1);
  CHECK(*held[0] == sent[2]);
  reader.reset();
  writer.reset();
}

}  // namespace flisp::core::runtime

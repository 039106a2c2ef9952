// The TopicInspector (what `flisp topic` and `flisp record` see) reads any
// topic as serialized bytes, the framework's own flisp/health included, which
// it also reads typed; and one participant refuses to carry a type both typed
// and serialized rather than hand one reader the other's samples. DDS domain 228.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>

#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/framework_topics.h"
#include "core/runtime/topic_inspector.h"
#include "core/type_info.h"
#include "flisp/msg/health.h"
#include "tests/support/child_process.h"
#include "tests/support/loopback_transport.h"

namespace flisp::core::runtime {
namespace {

using namespace std::chrono_literals;
using flisp::test::wait_until;

constexpr uint32_t kDomain = 228;

}  // namespace

TEST_CASE("the inspector reads flisp/health as bytes while it reads it typed", "[dds][inspector]") {
  DdsDomain process(kDomain, flisp::test::loopback_transport(), "inspected/process", "process=process");
  const QoS qos{Reliability::kReliable, Durability::kTransientLocal, 8, WhenBusy::kQueue};
  auto writer = process.create_writer(kHealthTopic, type_info<msg::ComponentHealth>(), qos);

  TopicInspector inspector(kDomain, flisp::test::loopback_transport());
  REQUIRE(inspector.wait_for_writer(kHealthTopic, 10s));
  std::atomic<int> samples{0};
  std::atomic<std::size_t> bytes{0};
  const TopicInspector::Subscription subscription =
      inspector.subscribe(kHealthTopic, [&](SerializedSample&& sample) {
        bytes = sample.bytes.size();
        ++samples;
      });
  CHECK(subscription.dds_type_name == type_info<msg::ComponentHealth>().dds_type_name);

  msg::ComponentHealth health;
  health.process("process");
  health.component_name("inspected");
  REQUIRE(wait_until([&] {
    writer->write(&health);
    return samples > 0 && !inspector.health().empty();
  }, 10s));
  CHECK(bytes > 4);  // encapsulation header and the two names
  CHECK(inspector.health().front().component_name() == "inspected");
  // The inspector's own participants are not listed as the topic's readers.
  CHECK(inspector.topic(kHealthTopic).readers.empty());
}

TEST_CASE("a participant carries a type either typed or serialized, not both", "[dds]") {
  DdsDomain dds(kDomain, flisp::test::loopback_transport(), "mixed/process", "process=mixed");
  const TypeInfo& type = type_info<msg::ComponentHealth>();
  const QoS qos{Reliability::kReliable, Durability::kVolatile, 4, WhenBusy::kQueue};
  auto typed = dds.create_reader("typed/topic", type, qos, [](const ErasedMessage&) {});
  CHECK_THROWS_WITH(dds.create_serialized_reader("other/topic", type.dds_type_name, qos,
                                                 [](SerializedSample&&) {}),
                    Catch::Contains("already used typed") && Catch::Contains("'other/topic'"));

  DdsDomain tool(kDomain, flisp::test::loopback_transport(), "mixed-tool", "process=tool");
  auto raw = tool.create_serialized_reader("raw/topic", type.dds_type_name, qos, [](SerializedSample&&) {});
  CHECK_THROWS_AS(tool.create_writer("typed/topic", type, qos), std::logic_error);
}

}  // namespace flisp::core::runtime

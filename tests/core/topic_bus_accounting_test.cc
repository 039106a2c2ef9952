// Lock-step accounting counts the samples sent to the deployment's own
// processes only: a tool's reader (flisp topic echo/hz, participant
// "flisp-topic-tool") gets every sample but never acknowledges one, so
// counting it would hold the barrier for good. DDS domain 170.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <memory>

#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/topic_bus.h"
#include "core/type_info.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"
#include "tests/support/loopback_transport.h"

namespace flisp::core::runtime {
namespace {

using namespace std::chrono_literals;
using flisp::test::wait_until;

constexpr uint32_t kDomain = 170;

const TypeInfo& pose_type() { return type_info<msg::PoseStamped>(); }

// A participant that reads "poses" straight from DDS and counts what it gets.
struct Listener {
  explicit Listener(const std::string& participant_name)
      : dds(kDomain, flisp::test::loopback_transport(), participant_name, "process=" + participant_name),
        reader(dds.create_reader("poses", pose_type(), QoS{},
                                 [this](const ErasedMessage&) { ++received; })) {}
  DdsDomain dds;
  std::atomic<int> received{0};
  std::unique_ptr<DdsReader> reader;
};

TEST_CASE("samples to readers outside the deployment are delivered, not counted for lock-step",
          "[topic_bus]") {
  DdsDomain dds(kDomain, flisp::test::loopback_transport(), "accounting/writer", "process=writer");
  TopicBus bus(dds);
  TopicPublisher& publisher = bus.add_publisher("poses", pose_type(), QoS{}, "test");
  bus.connect();
  const auto matched = [&](uint32_t readers) {
    return wait_until([&] { return publisher.route(true).remote_peers == readers; }, 30s);
  };
  const auto publish = [&] { publisher.publish(std::make_shared<const msg::PoseStamped>()); };

  // flisp topic's participant, and a process of a deployment whose name only
  // starts like ours.
  Listener tool("flisp-topic-tool");
  Listener stranger("accounting2/reader");
  REQUIRE(matched(2));
  publish();
  REQUIRE(wait_until([&] { return tool.received == 1 && stranger.received == 1; }, 30s));
  CHECK(bus.samples_sent() == 0);

  // Another process of this deployment counts, and acknowledges what it got.
  DdsDomain peer_dds(kDomain, flisp::test::loopback_transport(), "accounting/reader", "process=reader");
  TopicBus peer_bus(peer_dds);
  std::atomic<int> peer_received{0};
  peer_bus.add_subscriber("poses", pose_type(), QoS{}, "test",
                          [&](const ErasedMessage&) { ++peer_received; });
  peer_bus.connect();
  REQUIRE(matched(3));
  publish();
  REQUIRE(wait_until([&] { return peer_received == 1 && tool.received == 2; }, 30s));
  CHECK(bus.samples_sent() == 1);
  CHECK(peer_bus.samples_received() == 1);
  peer_bus.disconnect();
  bus.disconnect();
}

}  // namespace
}  // namespace flisp::core::runtime

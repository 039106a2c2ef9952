// A writer built from different IDL (another type hash) never delivers bytes
// to our reader, and the reader's process says so loudly. DDS domain 31.
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/dds_domain.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/log.h"
#include "tests/support/child_process.h"

namespace {
std::atomic<int> poses_received{0};

class CountingSink : public flisp::core::Component {
 public:
  explicit CountingSink(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<flisp::msg::PoseStamped>(
        "poses", [](const flisp::core::MessagePtr<flisp::msg::PoseStamped>&) { ++poses_received; });
  }
};
}  // namespace

FLISP_REGISTER_COMPONENT("test/counting_sink", CountingSink, "counts the poses it receives")

TEST_CASE("a writer with another type hash is refused and reported") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: hash_check
domain_id: 31
transport: {interfaces: [127.0.0.1]}
processes:
  - name: reader
    components:
      - {name: sink, type: test/counting_sink}
)", "hash_check.yaml");
  flisp::core::runtime::Process process(deployment, "reader");
  process.start();

  // A peer built from other IDL: same type name, different hash.
  flisp::core::runtime::DdsDomain peer(31, deployment.transport, "stale_peer", "process=stale_peer");
  std::mutex log_mutex;
  std::vector<std::string> log_lines;
  auto log_reader = peer.create_reader(
      "flisp/log", flisp::core::type_info<flisp::msg::LogRecord>(),
      flisp::core::QoS{flisp::core::Reliability::kReliable,
                       flisp::core::Durability::kTransientLocal, 64, flisp::core::WhenBusy::kQueue},
      [&](const flisp::core::ErasedMessage& message) {
        std::lock_guard<std::mutex> lock(log_mutex);
        log_lines.push_back(std::static_pointer_cast<const flisp::msg::LogRecord>(message)->text());
      });
  const auto& real = flisp::core::type_info<flisp::msg::PoseStamped>();
  const std::string stale_type = real.idl_name + "#0000000000000000";
  REQUIRE(stale_type != real.dds_type_name);
  auto writer = peer.create_serialized_writer("poses", stale_type, real.idl_text, {});

  auto mismatch_logged = [&] {
    std::lock_guard<std::mutex> lock(log_mutex);
    for (const auto& line : log_lines) {
      if (line.find("type mismatch on topic 'poses'") != std::string::npos &&
          line.find(stale_type) != std::string::npos &&
          line.find(real.dds_type_name) != std::string::npos) {
        return true;
      }
    }
    return false;
  };
  // The log topic is transient-local, so the report reaches us even if our
  // reader matched after it was written.
  REQUIRE(flisp::test::wait_until(mismatch_logged, std::chrono::seconds(20)));

  // Valid PoseStamped bytes under the stale name are never delivered.
  std::vector<uint8_t> bytes(4 + 128, 0);  // encapsulation + a zeroed PoseStamped body
  bytes[1] = 1;                              // CDR little endian
  for (int i = 0; i < 20; ++i) writer->write_serialized(bytes);
  CHECK_FALSE(writer->has_matched_readers());
  CHECK(poses_received == 0);
  process.stop();
}

// A process loads components from a deployment, connects them in-process
// without copies, and to other processes over Fast DDS. DDS domains 11-19.
#include <catch2/catch.hpp>

#include <map>
#include <mutex>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::MessagePtr;
using flisp::msg::PoseStamped;

// Messages each test collector received, by instance name.
std::mutex received_mutex;
std::map<std::string, std::vector<MessagePtr<PoseStamped>>> received;

std::vector<MessagePtr<PoseStamped>> received_by(const std::string& name) {
  std::lock_guard<std::mutex> lock(received_mutex);
  return received[name];
}

struct SourceParams {
  double period_s = 0.01;
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("period_s", period_s, "publish period [s]").positive();
  }
};

class PoseSource : public flisp::core::Component {
 public:
  explicit PoseSource(flisp::core::ComponentContext& context)
      : Component(context), params_(declare_parameters<SourceParams>()) {
    out_ = declare_output<PoseStamped>("poses");
    declare_timer("tick", params_.period_s, [this] {
      PoseStamped pose;
      pose.header().stamp(flisp::core::to_msg_time(clock().now()));
      pose.pose().position().x(static_cast<double>(count_++));
      out_.publish(pose);
    });
  }

 private:
  SourceParams params_;
  flisp::core::Output<PoseStamped> out_;
  int count_ = 0;
};

class PoseCollector : public flisp::core::Component {
 public:
  explicit PoseCollector(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>(
        "poses",
        [this](const MessagePtr<PoseStamped>& pose) {
          std::lock_guard<std::mutex> lock(received_mutex);
          received[name()].push_back(pose);
        },
        flisp::core::QoS{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile,
                         100, flisp::core::WhenBusy::kQueue});
  }
};

class ThrowingCollector : public flisp::core::Component {
 public:
  explicit ThrowingCollector(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>("poses", [](const MessagePtr<PoseStamped>&) {
      throw std::runtime_error("cannot handle poses");
    });
  }
};

}  // namespace

FLISP_REGISTER_COMPONENT("test/pose_source", PoseSource, "publishes poses with increasing x")
FLISP_REGISTER_COMPONENT("test/pose_collector", PoseCollector, "keeps what it receives")
FLISP_REGISTER_COMPONENT("test/throwing_collector", ThrowingCollector, "throws on every message")

TEST_CASE("components in one process share each message without copying") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: in_process
domain_id: 11
transport: {interfaces: [127.0.0.1]}
processes:
  - name: only
    components:
      - {name: source, type: test/pose_source, params: {period_s: 0.005}}
      - {name: first, type: test/pose_collector}
      - {name: second, type: test/pose_collector}
)", "in_process.yaml");
  flisp::core::runtime::Process process(deployment, "only");
  process.start();
  REQUIRE(flisp::test::wait_until(
      [] { return received_by("first").size() >= 10 && received_by("second").size() >= 10; },
      std::chrono::seconds(10)));
  process.stop();
  const auto first = received_by("first");
  const auto second = received_by("second");
  const std::size_t n = std::min(first.size(), second.size());
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(first[i].get() == second[i].get());  // the same object: no copy
    CHECK(first[i]->header().seq() == i);      // numbered per output port
    CHECK(first[i]->pose().position().x() == Approx(static_cast<double>(i)));
  }
}

TEST_CASE("components in two processes exchange messages over DDS") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: two_processes
domain_id: 12
transport: {interfaces: [127.0.0.1]}
processes:
  - name: producer
    components:
      - {name: remote_source, type: test/pose_source, params: {period_s: 0.01}, remap: {poses: test/poses}}
  - name: consumer
    components:
      - {name: remote_sink, type: test/pose_collector, remap: {poses: test/poses}}
)", "two_processes.yaml");
  flisp::core::runtime::Process consumer(deployment, "consumer");
  flisp::core::runtime::Process producer(deployment, "producer");
  consumer.start();
  producer.start();
  REQUIRE(flisp::test::wait_until([] { return received_by("remote_sink").size() >= 20; },
                                  std::chrono::seconds(20)));
  producer.stop();
  consumer.stop();
  const auto got = received_by("remote_sink");
  // Reliable delivery: once matched, consecutive sequence numbers.
  for (std::size_t i = 1; i < got.size(); ++i) {
    CHECK(got[i]->header().seq() == got[i - 1]->header().seq() + 1);
  }
}

TEST_CASE("a handler that throws makes the process report a component failure") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: failing
domain_id: 13
transport: {interfaces: [127.0.0.1]}
processes:
  - name: only
    components:
      - {name: source, type: test/pose_source}
      - {name: thrower, type: test/throwing_collector}
)", "failing.yaml");
  flisp::core::runtime::Process process(deployment, "only");
  process.start();
  CHECK(process.wait() == flisp::core::runtime::kExitComponentFailed);
  process.stop();
}

TEST_CASE("a topic carrying two types in one process is a config error naming both") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: clash
domain_id: 14
processes:
  - name: only
    components:
      - {name: source, type: test/pose_source, remap: {poses: shared}}
      - {name: clock, type: core/sim_clock, remap: {clock: shared}}
)", "clash.yaml");
  try {
    flisp::core::runtime::Process process(deployment, "only");
    FAIL("expected a ConfigError");
  } catch (const flisp::core::ConfigError& error) {
    const std::string what = error.what();
    CHECK_THAT(what, Catch::Contains("topic 'shared'"));
    CHECK_THAT(what, Catch::Contains("flisp::msg::ClockTick"));
    CHECK_THAT(what, Catch::Contains("flisp::msg::PoseStamped"));
  }
}

TEST_CASE("a remap or qos key that names no port stops the process from loading") {
  // As flisp check: a remap for a port the component does not have (another
  // version's, a typo) would otherwise leave the intended topic silently unread.
  for (const std::string line :
       {"      - {name: source, type: test/pose_source, remap: {odometry: ugv/odometry}}\n",
        "      - {name: source, type: test/pose_source, qos: {pose: {depth: 2}}}\n"}) {
    const auto deployment = flisp::core::parse_deployment(
        "name: keys\ndomain_id: 14\nprocesses:\n  - name: only\n    components:\n" + line,
        "keys.yaml");
    try {
      flisp::core::runtime::Process process(deployment, "only");
      FAIL("expected a ConfigError for: " << line);
    } catch (const flisp::core::ConfigError& error) {
      const std::string what = error.what();
      CHECK_THAT(what, Catch::Contains("keys.yaml:6:"));
      CHECK_THAT(what, Catch::Contains("is not a port; ports: poses (output)"));
    }
  }
}

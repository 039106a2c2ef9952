// Stopping a process while samples keep arriving from another process: the
// component's stop() is its last call, Process::stop() returns, and a process
// that never started can be destroyed. DDS domains 140-141.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::MessagePtr;
using flisp::msg::PoseStamped;
using namespace std::chrono_literals;

struct SourceParams {
  double period_s = 0.001;
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("period_s", period_s, "publish period [s]").positive();
  }
};

// Publishes a pose every period_s (faster than SlowSink handles them).
class FastSource : public flisp::core::Component {
 public:
  explicit FastSource(flisp::core::ComponentContext& context)
      : Component(context), params_(declare_parameters<SourceParams>()) {
    out_ = declare_output<PoseStamped>("poses");
    declare_timer("tick", params_.period_s, [this] { out_.publish(PoseStamped{}); });
  }

 private:
  SourceParams params_;
  flisp::core::Output<PoseStamped> out_;
};

// What the (one) SlowSink of a test saw.
std::atomic<int> handled{0};
std::atomic<int> handled_after_stop{0};
std::atomic<bool> sink_stopped{false};

void reset_sink_record() {
  handled = 0;
  handled_after_stop = 0;
  sink_stopped = false;
}

// Each message takes 20 ms: samples arrive faster than they are handled, so
// its queue is never empty while the source runs.
class SlowSink : public flisp::core::Component {
 public:
  explicit SlowSink(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>(
        "poses",
        [](const MessagePtr<PoseStamped>&) {
          if (sink_stopped) ++handled_after_stop;
          std::this_thread::sleep_for(20ms);
          ++handled;
        },
        flisp::core::QoS{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile,
                         10, flisp::core::WhenBusy::kQueue});
  }
  void stop() override { sink_stopped = true; }
};

// Takes 200 ms to destroy: the components destroyed before it would get
// samples meanwhile if their DDS readers were still alive.
class SlowToDestroy : public flisp::core::Component {
 public:
  explicit SlowToDestroy(flisp::core::ComponentContext& context) : Component(context) {}
  ~SlowToDestroy() override { std::this_thread::sleep_for(200ms); }
};

}  // namespace

FLISP_REGISTER_COMPONENT("test/fast_source", FastSource, "publishes a pose every period_s")
FLISP_REGISTER_COMPONENT("test/slow_sink", SlowSink, "takes 20 ms per pose")
FLISP_REGISTER_COMPONENT("test/slow_to_destroy", SlowToDestroy, "sleeps in its destructor")

TEST_CASE("a process stopped while another keeps sending: stop() is the last call and returns") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: shutdown_under_load
domain_id: 140
transport: {interfaces: [127.0.0.1]}
processes:
  - name: sender
    components:
      - {name: source, type: test/fast_source, remap: {poses: shutdown/poses}}
  - name: receiver
    components:
      - {name: sink, type: test/slow_sink, remap: {poses: shutdown/poses}}
)", "shutdown_under_load.yaml");
  reset_sink_record();
  flisp::core::runtime::Process sender(deployment, "sender");
  flisp::core::runtime::Process receiver(deployment, "receiver");
  receiver.start();
  sender.start();
  REQUIRE(flisp::test::wait_until([] { return handled >= 3; }, 20s));

  auto stopping = std::async(std::launch::async, [&receiver] { receiver.stop(); });
  // At most the 10 queued samples (0.2 s) are handled before the component's
  // stop(); allow for a slow machine.
  const bool returned = stopping.wait_for(10s) == std::future_status::ready;
  sender.stop();  // lets a receiver that does not stop on its own finish
  stopping.wait();
  CHECK(returned);
  CHECK(sink_stopped);
  CHECK(handled_after_stop == 0);
}

TEST_CASE("a process that never started is destroyed while samples arrive over DDS") {
  const auto deployment = flisp::core::parse_deployment(R"(
name: never_started
domain_id: 141
transport: {interfaces: [127.0.0.1]}
processes:
  - name: sender
    components:
      - {name: source, type: test/fast_source, remap: {poses: unstarted/poses}}
  - name: receiver
    components:
      - {name: sink, type: test/slow_sink, remap: {poses: unstarted/poses}}
      - {name: slow, type: test/slow_to_destroy}
)", "never_started.yaml");
  reset_sink_record();
  flisp::core::runtime::Process sender(deployment, "sender");
  sender.start();
  for (int round = 0; round < 5; ++round) {
    INFO("round " << round);
    // Constructed (its DDS reader exists and matches) but never started: the
    // sink's host is destroyed 200 ms before the process's participant.
    flisp::core::runtime::Process receiver(deployment, "receiver");
    std::this_thread::sleep_for(100ms);
  }
  sender.stop();
  CHECK(handled == 0);  // never started: no handler ran
}

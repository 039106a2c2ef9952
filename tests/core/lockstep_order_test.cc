// Lock-step delivery order: the timers of a step see exactly the samples of
// earlier steps, in one process or across two, and the next step begins only
// once the work a step caused is done: along a chain back to a component the
// process already found idle, and in a process whose acknowledgement was
// overtaken by those of processes it sent samples to. DDS domains 155-158.
#include <catch2/catch.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::MessagePtr;
using flisp::core::TimeNs;
using flisp::msg::PoseStamped;

constexpr TimeNs kStepNs = 10'000'000;  // sim_clock step_s 0.01 below

const flisp::core::QoS kQueue{flisp::core::Reliability::kReliable,
                              flisp::core::Durability::kVolatile, 100,
                              flisp::core::WhenBusy::kQueue};

// What the test components saw; each test resets it.
struct Seen {
  std::mutex mutex;
  std::vector<std::pair<TimeNs, TimeNs>> samples;  // (the sampler's time, newest stamp it had)
  std::vector<std::pair<TimeNs, TimeNs>> handled;  // (stamp, the reader's clock when done)
};
Seen seen;

void reset_seen() {
  std::lock_guard<std::mutex> lock(seen.mutex);
  seen.samples.clear();
  seen.handled.clear();
}

PoseStamped stamped(TimeNs now) {
  PoseStamped pose;
  pose.header().stamp(flisp::core::to_msg_time(now));
  return pose;
}

// Publishes a pose stamped now at every step, at once.
class StepSource : public flisp::core::Component {
 public:
  explicit StepSource(flisp::core::ComponentContext& context) : Component(context) {
    out_ = declare_output<PoseStamped>("poses", kQueue);
    declare_timer("tick", 0.01, [this] { out_.publish(stamped(clock().now())); });
  }

 private:
  flisp::core::Output<PoseStamped> out_;
};

// A timer with nothing to do: many of them make the process take a while to
// queue one step's timers.
class IdleTicker : public flisp::core::Component {
 public:
  explicit IdleTicker(flisp::core::ComponentContext& context) : Component(context) {
    declare_timer("tick", 0.01, [] {});
  }
};

// At every step, notes the newest pose it has received.
class StepSampler : public flisp::core::Component {
 public:
  explicit StepSampler(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>(
        "poses", [this](const MessagePtr<PoseStamped>& pose) { newest_ = flisp::core::stamp_of(*pose); },
        kQueue);
    declare_timer("tick", 0.01, [this] {
      std::lock_guard<std::mutex> lock(seen.mutex);
      seen.samples.emplace_back(clock().now(), newest_);
    });
  }

 private:
  TimeNs newest_ = -1;
};

// Publishes a pose stamped now every 0.1 s, 20 ms of work after the tick.
class SlowSource : public flisp::core::Component {
 public:
  explicit SlowSource(flisp::core::ComponentContext& context) : Component(context) {
    out_ = declare_output<PoseStamped>("poses", kQueue);
    declare_timer("tick", 0.1, [this] {
      const TimeNs now = clock().now();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      out_.publish(stamped(now));
    });
  }

 private:
  flisp::core::Output<PoseStamped> out_;
};

// Handles each pose with 20 ms of work and notes the clock when done.
class SlowReader : public flisp::core::Component {
 public:
  explicit SlowReader(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>(
        "poses",
        [this](const MessagePtr<PoseStamped>& pose) {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
          std::lock_guard<std::mutex> lock(seen.mutex);
          seen.handled.emplace_back(flisp::core::stamp_of(*pose), clock().now());
        },
        kQueue);
  }
};

// Passes each pose on at once.
class Relay : public flisp::core::Component {
 public:
  explicit Relay(flisp::core::ComponentContext& context) : Component(context) {
    out_ = declare_output<PoseStamped>("out", kQueue);
    declare_input<PoseStamped>(
        "in", [this](const MessagePtr<PoseStamped>& pose) { out_.publish(*pose); }, kQueue);
  }

 private:
  flisp::core::Output<PoseStamped> out_;
};

// Takes each pose and does nothing with it.
class Sink : public flisp::core::Component {
 public:
  explicit Sink(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>("poses", [](const MessagePtr<PoseStamped>&) {}, kQueue);
  }
};

std::size_t samples_seen() {
  std::lock_guard<std::mutex> lock(seen.mutex);
  return seen.samples.size();
}

std::size_t handled_seen() {
  std::lock_guard<std::mutex> lock(seen.mutex);
  return seen.handled.size();
}

void run(const std::string& yaml, const std::vector<std::string>& names,
         const std::function<bool()>& done) {
  reset_seen();
  const auto deployment = flisp::core::parse_deployment(yaml, "lockstep_order.yaml");
  std::vector<std::unique_ptr<flisp::core::runtime::Process>> processes;
  for (const auto& name : names) {
    processes.push_back(std::make_unique<flisp::core::runtime::Process>(deployment, name));
  }
  for (auto& process : processes) process->start();
  const bool finished = flisp::test::wait_until(done, std::chrono::seconds(120));
  for (auto& process : processes) process->stop();
  REQUIRE(finished);
}

std::string clock_component(const std::string& processes, const std::string& step_s,
                            const std::string& duration_s) {
  return "      - name: clock\n"
         "        type: core/sim_clock\n"
         "        params: {step_s: " + step_s + ", real_time_factor: 0, duration_s: " + duration_s +
         ", lockstep_processes: [" + processes + "]}\n"
         "        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}\n";
}

// The source first and the sampler last, many timers between them: without
// an order, the source's pose of a step would often reach the sampler before
// the process had queued the sampler's own timer of that step.
std::string source_and_sampler(int domain_id, bool two_processes) {
  std::string tickers;
  for (int i = 0; i < 30; ++i) {
    tickers += "      - {name: ticker" + std::to_string(i) + ", type: test/idle_ticker}\n";
  }
  const std::string source = "      - {name: source, type: test/step_source}\n";
  const std::string processes = two_processes ? "sources, sampling" : "only";
  std::string yaml = "name: lockstep_order\n"
                     "domain_id: " + std::to_string(domain_id) + "\n"
                     "transport: {interfaces: [127.0.0.1]}\n"
                     "clock: {mode: lockstep}\n"
                     "processes:\n"
                     "  - name: " + std::string(two_processes ? "sources" : "only") + "\n"
                     "    components:\n" +
                     clock_component(processes, "0.01", "1.0") + source;
  if (two_processes) yaml += "  - name: sampling\n    components:\n";
  return yaml + tickers + "      - {name: sampler, type: test/step_sampler}\n";
}

void check_samples_from_earlier_steps_only() {
  std::lock_guard<std::mutex> lock(seen.mutex);
  REQUIRE(seen.samples.size() >= 90);
  std::size_t same_step = 0;
  std::size_t previous_step = 0;
  for (const auto& [now, newest] : seen.samples) {
    if (newest == now) ++same_step;
    if (newest == now - kStepNs) ++previous_step;
  }
  CHECK(same_step == 0);
  // And by the barrier the pose of the step before is always there (the first
  // step has none yet).
  CHECK(previous_step == seen.samples.size() - 1);
}

void check_handled_at_their_step() {
  std::lock_guard<std::mutex> lock(seen.mutex);
  for (const auto& [stamp, clock_when_done] : seen.handled) {
    INFO("pose stamped " << stamp);
    CHECK(clock_when_done == stamp);  // not the next step's time
  }
}

}  // namespace

FLISP_REGISTER_COMPONENT("test/step_source", StepSource, "publishes a pose at every step")
FLISP_REGISTER_COMPONENT("test/idle_ticker", IdleTicker, "a timer that does nothing")
FLISP_REGISTER_COMPONENT("test/step_sampler", StepSampler, "notes the newest pose at every step")
FLISP_REGISTER_COMPONENT("test/slow_source", SlowSource, "publishes a pose 20 ms into a step")
FLISP_REGISTER_COMPONENT("test/slow_reader", SlowReader, "takes 20 ms for each pose")
FLISP_REGISTER_COMPONENT("test/relay", Relay, "passes each pose on")
FLISP_REGISTER_COMPONENT("test/sink", Sink, "takes poses and does nothing")

TEST_CASE("lock-step in one process: a timer never sees a sample of its own step") {
  run(source_and_sampler(155, false), {"only"}, [] { return samples_seen() >= 95; });
  check_samples_from_earlier_steps_only();
}

TEST_CASE("lock-step across processes: a timer never sees a sample of its own step") {
  run(source_and_sampler(156, true), {"sampling", "sources"}, [] { return samples_seen() >= 95; });
  check_samples_from_earlier_steps_only();
}

TEST_CASE("lock-step: a step waits for work along a chain back to an idle component") {
  // The reader comes before the source: the process has already found it idle
  // when the source, 20 ms into the step, gives it work.
  run("name: lockstep_chain\n"
      "domain_id: 157\n"
      "transport: {interfaces: [127.0.0.1]}\n"
      "clock: {mode: lockstep}\n"
      "processes:\n"
      "  - name: only\n"
      "    components:\n" +
          clock_component("only", "0.1", "1.0") +
          "      - {name: reader, type: test/slow_reader}\n"
          "      - {name: source, type: test/slow_source}\n",
      {"only"}, [] { return handled_seen() >= 8; });
  check_handled_at_their_step();
}

TEST_CASE("lock-step across processes: a step waits for a process whose ack was overtaken") {
  // "relays" acknowledges at once, then gets the source's pose 20 ms into the
  // step: it passes it on to "sink", which acknowledges that, and reads it
  // for 20 ms before it can acknowledge again. Meanwhile the latest
  // acknowledgements balance: the relayed pose received stands in for the
  // source's, which "relays" has not acknowledged yet.
  run("name: lockstep_overtaken\n"
      "domain_id: 158\n"
      "transport: {interfaces: [127.0.0.1]}\n"
      "clock: {mode: lockstep}\n"
      "processes:\n"
      "  - name: source\n"
      "    components:\n" +
          clock_component("source, relays, sink", "0.1", "1.0") +
          "      - {name: source, type: test/slow_source}\n"
          "  - name: relays\n"
          "    components:\n"
          "      - {name: relay, type: test/relay, remap: {in: poses, out: relayed}}\n"
          "      - {name: reader, type: test/slow_reader}\n"
          "  - name: sink\n"
          "    components:\n"
          "      - {name: sink, type: test/sink, remap: {poses: relayed}}\n",
      {"sink", "relays", "source"}, [] { return handled_seen() >= 8; });
  check_handled_at_their_step();
}

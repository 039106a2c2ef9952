// Simulated and lock-step time: timers follow the clock topic, and in lock-step
// mode each step's work (in this process and in others) is done before the
// next tick. DDS domains 21-29.
#include <catch2/catch.hpp>

#include <mutex>
#include <vector>

#include "components/sim_clock/lockstep_barrier.h"
#include "core/component.h"
#include "core/component_registry.h"
#include "core/deployment.h"
#include "core/runtime/process.h"
#include "flisp/msg/geometry.h"
#include "tests/support/child_process.h"

namespace {

using flisp::core::MessagePtr;
using flisp::msg::PoseStamped;

struct Observation {
  flisp::core::TimeNs stamp;     // when the message was made (sim time)
  flisp::core::TimeNs handled;   // the receiver's clock when it handled it
};
std::mutex observed_mutex;
std::vector<Observation> observed;

std::size_t observed_count() {
  std::lock_guard<std::mutex> lock(observed_mutex);
  return observed.size();
}

class StampedSource : public flisp::core::Component {
 public:
  explicit StampedSource(flisp::core::ComponentContext& context) : Component(context) {
    out_ = declare_output<PoseStamped>("poses");
    declare_timer("tick", 0.1, [this] {
      PoseStamped pose;
      pose.header().stamp(flisp::core::to_msg_time(clock().now()));
      out_.publish(pose);
    });
  }

 private:
  flisp::core::Output<PoseStamped> out_;
};

class ClockObserver : public flisp::core::Component {
 public:
  explicit ClockObserver(flisp::core::ComponentContext& context) : Component(context) {
    declare_input<PoseStamped>(
        "poses",
        [this](const MessagePtr<PoseStamped>& pose) {
          std::lock_guard<std::mutex> lock(observed_mutex);
          observed.push_back({flisp::core::stamp_of(*pose), clock().now()});
        },
        flisp::core::QoS{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile,
                         100, flisp::core::WhenBusy::kQueue});
  }
};

void run_lockstep(const std::string& yaml, const std::vector<std::string>& processes) {
  {
    std::lock_guard<std::mutex> lock(observed_mutex);
    observed.clear();
  }
  const auto deployment = flisp::core::parse_deployment(yaml, "lockstep.yaml");
  std::vector<std::unique_ptr<flisp::core::runtime::Process>> running;
  for (const auto& name : processes) {
    running.push_back(std::make_unique<flisp::core::runtime::Process>(deployment, name));
  }
  for (auto& process : running) process->start();
  REQUIRE(flisp::test::wait_until([] { return observed_count() >= 10; }, std::chrono::seconds(30)));
  for (auto& process : running) process->stop();
}

// A step's messages are handled at that step's time, in one process or
// across processes: a sample that overtook the tick that caused it (they
// travel on different topics) waits for it (core/runtime/step_gate.h).
void check_each_step_handled_at_its_time() {
  std::lock_guard<std::mutex> lock(observed_mutex);
  REQUIRE(observed.size() == 10);
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const flisp::core::TimeNs expected = static_cast<flisp::core::TimeNs>(i + 1) * 100000000;
    CHECK(observed[i].stamp == expected);  // timers fire on the simulated grid
    CHECK(observed[i].handled == expected);  // neither early nor after the clock moved on
  }
}

}  // namespace

FLISP_REGISTER_COMPONENT("test/stamped_source", StampedSource, "publishes a pose every 0.1 s")
FLISP_REGISTER_COMPONENT("test/clock_observer", ClockObserver, "records stamps and handling time")

TEST_CASE("lock-step in one process: every step finishes before the next tick") {
  run_lockstep(R"(
name: lockstep_one
domain_id: 21
transport: {interfaces: [127.0.0.1]}
clock: {mode: lockstep}
processes:
  - name: only
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.1, real_time_factor: 0, duration_s: 1.0, lockstep_processes: [only]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - {name: source, type: test/stamped_source}
      - {name: observer, type: test/clock_observer}
)", {"only"});
  check_each_step_handled_at_its_time();
}

TEST_CASE("lock-step across processes: samples in flight hold the next tick") {
  run_lockstep(R"(
name: lockstep_two
domain_id: 22
transport: {interfaces: [127.0.0.1]}
clock: {mode: lockstep}
processes:
  - name: producer
    components:
      - name: clock
        type: core/sim_clock
        params: {step_s: 0.1, real_time_factor: 0, duration_s: 1.0, lockstep_processes: [producer, consumer]}
        remap: {clock: flisp/clock, clock_ack: flisp/clock_ack}
      - {name: source, type: test/stamped_source}
  - name: consumer
    components:
      - {name: observer, type: test/clock_observer}
)", {"consumer", "producer"});
  check_each_step_handled_at_its_time();
}

TEST_CASE("the lock-step barrier needs every ack and no sample in flight") {
  flisp::sim_clock::LockstepBarrier barrier({"a", "b"});
  CHECK_FALSE(barrier.complete(0));  // nobody has announced itself yet
  barrier.acknowledge("a", 0, 0, 0);
  barrier.acknowledge("b", 0, 0, 0);
  CHECK(barrier.complete(0));
  CHECK_FALSE(barrier.complete(1));
  barrier.acknowledge("a", 1, 3, 0);
  CHECK(barrier.missing(1) == std::vector<std::string>{"b"});
  barrier.acknowledge("b", 1, 0, 2);
  CHECK_FALSE(barrier.complete(1));  // one of a's three samples is still in flight
  CHECK(barrier.in_flight() == 1);
  barrier.acknowledge("b", 1, 0, 3);
  CHECK(barrier.complete(1));
  CHECK(barrier.samples_sent() == 3);  // what sim_clock's second round compares
  CHECK(barrier.samples_received() == 3);
  barrier.acknowledge("stranger", 1, 100, 0);  // not expected: ignored
  CHECK(barrier.complete(1));
  // A receipt beyond the sends (a history sample to a late reader) holds nothing back.
  barrier.acknowledge("a", 2, 3, 0);
  barrier.acknowledge("b", 2, 0, 4);
  CHECK(barrier.in_flight() == -1);
  CHECK(barrier.complete(2));
}

// The executor runs one component's handlers one at a time and applies each
// input's when-busy policy.
#include <catch2/catch.hpp>

#include <atomic>
#include <vector>

#include "core/runtime/executor.h"
#include "tests/support/blocking_gate.h"

using flisp::core::ErasedMessage;
using flisp::core::QoS;
using flisp::core::WhenBusy;
using flisp::core::runtime::Executor;

namespace {
using flisp::test::BlockingGate;

ErasedMessage number(int n) { return std::make_shared<const int>(n); }
}  // namespace

TEST_CASE("keep-latest input hands the newest message to a busy handler") {
  Executor executor("test", [](const std::string&) {});
  BlockingGate gate;
  std::vector<int> seen;
  const QoS qos{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile, 1,
                WhenBusy::kKeepLatest};
  const auto input = executor.add_input(qos, [&](const ErasedMessage& m) {
    const int n = *std::static_pointer_cast<const int>(m);
    if (n == 0) gate.wait();
    seen.push_back(n);
  });
  executor.start();
  executor.post_message(input, number(0));
  gate.wait_entered();
  for (int n = 1; n <= 5; ++n) executor.post_message(input, number(n));
  gate.release();
  executor.wait_idle();
  CHECK(seen == std::vector<int>{0, 5});
  CHECK(executor.input_counters(input).received == 6);
  CHECK(executor.input_counters(input).dropped == 4);
}

TEST_CASE("queue input keeps up to depth messages, dropping the oldest") {
  Executor executor("test", [](const std::string&) {});
  BlockingGate gate;
  std::vector<int> seen;
  const QoS qos{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile, 3,
                WhenBusy::kQueue};
  const auto input = executor.add_input(qos, [&](const ErasedMessage& m) {
    const int n = *std::static_pointer_cast<const int>(m);
    if (n == 0) gate.wait();
    seen.push_back(n);
  });
  executor.start();
  executor.post_message(input, number(0));
  gate.wait_entered();
  for (int n = 1; n <= 5; ++n) executor.post_message(input, number(n));
  gate.release();
  executor.wait_idle();
  CHECK(seen == std::vector<int>{0, 3, 4, 5});
  CHECK(executor.input_counters(input).dropped == 2);
}

TEST_CASE("handlers of one executor never run concurrently and keep arrival order") {
  Executor executor("test", [](const std::string&) {});
  std::atomic<int> running{0};
  std::atomic<int> max_running{0};
  std::vector<int> order;
  const QoS qos{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile, 1000,
                WhenBusy::kQueue};
  auto handler = [&](const ErasedMessage& m) {
    const int now = ++running;
    max_running = std::max(max_running.load(), now);
    order.push_back(*std::static_pointer_cast<const int>(m));
    --running;
  };
  const auto a = executor.add_input(qos, handler);
  const auto b = executor.add_input(qos, handler);
  executor.start();
  for (int n = 0; n < 200; ++n) executor.post_message(n % 2 ? a : b, number(n));
  executor.wait_idle();
  CHECK(max_running == 1);
  REQUIRE(order.size() == 200);
  for (int n = 0; n < 200; ++n) CHECK(order[static_cast<std::size_t>(n)] == n);
}

TEST_CASE("a timer tick is not queued twice while the previous one waits") {
  Executor executor("test", [](const std::string&) {});
  BlockingGate gate;
  int ticks = 0;
  const QoS qos{};
  const auto input = executor.add_input(qos, [&](const ErasedMessage&) { gate.wait(); });
  const auto timer = executor.add_timer([&] { ++ticks; });
  executor.start();
  executor.post_message(input, number(0));
  gate.wait_entered();
  for (int i = 0; i < 5; ++i) executor.post_timer(timer);
  gate.release();
  executor.wait_idle();
  CHECK(ticks == 1);
  CHECK(executor.missed_timer_ticks() == 4);
}

TEST_CASE("a throwing handler reports the failure and stops the executor") {
  std::string failure;
  Executor executor("test", [&](const std::string& what) { failure = what; });
  const auto input = executor.add_input(QoS{}, [](const ErasedMessage&) {
    throw std::runtime_error("bad frame");
  });
  executor.start();
  executor.post_message(input, number(1));
  executor.wait_idle();
  CHECK(executor.failed());
  CHECK(failure == "bad frame");
}

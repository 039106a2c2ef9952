// QoS::run_inline: a handler runs on the delivering thread when its executor is
// idle, and otherwise queues as any input; handlers stay one at a time and in
// order, and stop() waits for a handler running inline elsewhere.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/runtime/executor.h"
#include "tests/support/blocking_gate.h"

using flisp::core::ErasedMessage;
using flisp::core::QoS;
using flisp::core::WhenBusy;
using flisp::core::runtime::Executor;

namespace {
QoS inline_queue(uint32_t depth) {
  QoS qos{flisp::core::Reliability::kReliable, flisp::core::Durability::kVolatile, depth,
          WhenBusy::kQueue};
  qos.run_inline = true;
  return qos;
}

ErasedMessage number(int n) { return std::make_shared<const int>(n); }
int value(const ErasedMessage& m) { return *std::static_pointer_cast<const int>(m); }

using flisp::test::BlockingGate;
}  // namespace

TEST_CASE("an idle executor runs a run_inline handler on the posting thread") {
  Executor executor("test", [](const std::string&) {});
  std::thread::id ran_on;
  int seen = -1;
  const auto input = executor.add_input(inline_queue(4), [&](const ErasedMessage& m) {
    ran_on = std::this_thread::get_id();
    seen = value(m);
  });
  executor.start();
  executor.post_message(input, number(7));
  // Inline: done when post_message returns, on this thread.
  CHECK(seen == 7);
  CHECK(ran_on == std::this_thread::get_id());
  CHECK(executor.input_counters(input).received == 1);
  executor.stop();
}

TEST_CASE("a run_inline message queues behind a busy handler and keeps arrival order") {
  Executor executor("test", [](const std::string&) {});
  BlockingGate latch;
  std::vector<int> seen;
  std::vector<std::thread::id> threads;
  const auto input = executor.add_input(inline_queue(8), [&](const ErasedMessage& m) {
    if (value(m) == 0) latch.wait();
    seen.push_back(value(m));
    threads.push_back(std::this_thread::get_id());
  });
  const auto timer = executor.add_timer([&] { seen.push_back(100); });
  executor.start();
  std::thread first([&] { executor.post_message(input, number(0)); });  // runs inline there
  latch.wait_entered();
  executor.post_timer(timer);              // queued: the executor is busy
  executor.post_message(input, number(1));  // queued behind the timer, not inline
  executor.post_message(input, number(2));
  latch.release();
  first.join();
  executor.wait_idle();
  CHECK(seen == std::vector<int>{0, 100, 1, 2});
  REQUIRE(threads.size() == 3);
  // 1 and 2 ran on the executor's own thread, not on this one.
  CHECK(threads[1] != std::this_thread::get_id());
  CHECK(threads[2] != std::this_thread::get_id());
  executor.stop();
}

TEST_CASE("run_inline handlers from many threads never overlap each other or the timers") {
  Executor executor("test", [](const std::string&) {});
  std::atomic<int> running{0};
  std::atomic<int> overlaps{0};
  std::atomic<int> handled{0};
  const auto body = [&] {
    if (running.fetch_add(1) != 0) overlaps.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::microseconds(20));
    running.fetch_sub(1);
    handled.fetch_add(1);
  };
  const auto input = executor.add_input(inline_queue(1000), [&](const ErasedMessage&) { body(); });
  const auto timer = executor.add_timer(body);
  executor.start();
  constexpr int kThreads = 4;
  constexpr int kEach = 200;
  std::vector<std::thread> posters;
  for (int t = 0; t < kThreads; ++t) {
    posters.emplace_back([&] {
      for (int i = 0; i < kEach; ++i) {
        executor.post_message(input, number(i));
        if (i % 10 == 0) executor.post_timer(timer);
      }
    });
  }
  for (auto& poster : posters) poster.join();
  executor.wait_idle();
  CHECK(overlaps == 0);
  CHECK(handled == kThreads * kEach + static_cast<int>(kThreads * kEach / 10) -
                       static_cast<int>(executor.missed_timer_ticks()));
  CHECK(executor.input_counters(input).dropped == 0);
  executor.stop();
}

TEST_CASE("disable_inline runs run_inline inputs on the executor thread") {
  Executor executor("test", [](const std::string&) {});
  std::thread::id ran_on;
  const auto input = executor.add_input(
      inline_queue(4), [&](const ErasedMessage&) { ran_on = std::this_thread::get_id(); });
  executor.disable_inline();
  executor.start();
  executor.post_message(input, number(1));
  executor.wait_idle();
  CHECK(ran_on != std::thread::id());
  CHECK(ran_on != std::this_thread::get_id());
  executor.stop();
}

TEST_CASE("stop() waits for a handler running inline on another thread") {
  Executor executor("test", [](const std::string&) {});
  BlockingGate latch;
  std::atomic<bool> finished{false};
  const auto input = executor.add_input(inline_queue(4), [&](const ErasedMessage&) {
    latch.wait();
    finished = true;
  });
  executor.start();
  std::thread poster([&] { executor.post_message(input, number(1)); });
  latch.wait_entered();
  std::atomic<bool> stopped{false};
  std::thread stopper([&] {
    executor.stop();
    stopped = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK_FALSE(stopped);  // still waiting for the inline handler
  latch.release();
  stopper.join();
  poster.join();
  CHECK(finished);
  CHECK(stopped);
}

TEST_CASE("a run_inline handler that throws fails the executor like any handler") {
  std::string failure;
  Executor executor("test", [&](const std::string& what) { failure = what; });
  int later = 0;
  const auto input = executor.add_input(inline_queue(4), [&](const ErasedMessage& m) {
    if (value(m) == 1) throw std::runtime_error("bad cloud");
    ++later;
  });
  executor.start();
  executor.post_message(input, number(1));
  CHECK(executor.failed());
  CHECK(failure == "bad cloud");
  executor.post_message(input, number(2));  // refused once failed
  executor.wait_idle();
  CHECK(later == 0);
  executor.stop();
}

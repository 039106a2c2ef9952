// One component's executor: a thread that runs its input handlers and timers
// one at a time, in arrival order, applying each input's when-busy policy.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/component.h"
#include "core/runtime/latency_stats.h"

namespace flisp::core::runtime {

/// Counters of one input, readable from any thread.
struct InputCounters {
  std::atomic<uint64_t> received{0};
  std::atomic<uint64_t> dropped{0};  ///< discarded by the when-busy policy
};

/// What threw, once an executor failed: the kind of work, its index (input or
/// timer, as add_input()/add_timer() returned) and the exception's type.
struct FailedWork {
  enum Kind { kInput, kTimer, kTask } kind = kTask;
  std::size_t index = 0;
  std::string exception_type;  ///< demangled, e.g. "std::runtime_error"
};

class Executor {
 public:
  /// `on_failure` is called (on the executor thread) when a handler throws,
  /// with failed_work() already set; the executor then stops running handlers.
  Executor(std::string name, std::function<void(const std::string& what)> on_failure);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  /// Registers an input before start(); returns its index.
  std::size_t add_input(const QoS& qos, ErasedHandler handler);
  /// Registers a timer before start(); returns its index.
  std::size_t add_timer(std::function<void()> handler);

  void start();
  /// From now on messages and timer ticks are dropped (messages still counted
  /// as received): work queued before still runs, and a task posted after this
  /// (the component's stop()) is the last work. Without it a component could
  /// get messages after its stop(), and an input fed faster than its handler
  /// would keep the queue from ever draining (wait_idle() would not return).
  void close_inputs();
  /// Finishes the running handler, discards pending work and joins the thread.
  void stop();

  /// Thread-safe; applies the input's when-busy policy. An input with
  /// QoS::run_inline runs its handler here, on the caller's thread, when the
  /// executor is idle (nothing queued or running), unless disable_inline().
  void post_message(std::size_t input, const ErasedMessage& message);
  /// Every handler runs on the executor thread from now on, whatever the
  /// inputs' run_inline (lock-step: StepGate::open delivers under its lock, and
  /// an inline handler that publishes would re-enter it).
  void disable_inline() { inline_allowed_ = false; }
  /// Thread-safe; a timer whose previous tick has not run yet is not queued
  /// twice (the missed tick is counted).
  void post_timer(std::size_t timer);
  /// Runs `task` on the executor thread (lifecycle calls).
  void post_task(std::function<void()> task);

  /// Blocks until no work is queued or running (lock-step clocks).
  void wait_idle();
  /// Work items (messages, timer ticks, tasks) accepted so far: one that did
  /// not change across a wait_idle() of every executor saw them all idle at once.
  uint64_t work_accepted() const { return work_accepted_; }

  const InputCounters& input_counters(std::size_t input) const { return *inputs_[input].counters; }
  uint64_t missed_timer_ticks() const { return missed_timer_ticks_; }
  LatencyStats& handler_latency() { return latency_; }
  bool failed() const { return failed_; }
  /// Valid once failed(): read it in on_failure, or after failed() is true.
  const FailedWork& failed_work() const { return failed_work_; }
  /// CPU time used by the executor thread so far [s].
  double thread_cpu_seconds() const;

 private:
  struct Input {
    QoS qos;
    ErasedHandler handler;
    std::deque<ErasedMessage> pending;
    std::unique_ptr<InputCounters> counters;
  };
  struct Timer {
    std::function<void()> handler;
    bool pending = false;
  };
  // A queued unit of work: an input index, a timer index or a task.
  struct Work {
    enum Kind { kInput, kTimer, kTask } kind;
    std::size_t index;
    std::function<void()> task;
  };

  void loop();
  void run(const std::function<void()>& body, FailedWork::Kind kind, std::size_t index);
  /// post_message()'s inline case; `lock` holds mutex_ on entry and on return.
  void run_inline(std::unique_lock<std::mutex>& lock, Input& input, const ErasedMessage& message);

  std::string name_;
  std::function<void(const std::string&)> on_failure_;
  std::vector<Input> inputs_;
  std::vector<Timer> timers_;
  std::deque<Work> queue_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  bool running_ = false;
  bool accepting_ = false;  // messages and timer ticks are queued (close_inputs())
  bool busy_ = false;  // a handler, timer or task runs (on the executor thread or inline)
  std::atomic<bool> inline_allowed_{true};
  std::atomic<bool> failed_{false};
  FailedWork failed_work_;  // written once, before failed_ is set
  std::atomic<uint64_t> missed_timer_ticks_{0};
  std::atomic<uint64_t> work_accepted_{0};  // incremented with the queue's mutex held
  LatencyStats latency_;
  std::thread thread_;
};

}  // namespace flisp::core::runtime

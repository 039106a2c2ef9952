#include "core/runtime/executor.h"

#include <pthread.h>
#include <time.h>

#include <cxxabi.h>

#include <cassert>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <typeinfo>

namespace flisp::core::runtime {

Executor::Executor(std::string name, std::function<void(const std::string&)> on_failure)
    : name_(std::move(name)), on_failure_(std::move(on_failure)) {}

Executor::~Executor() { stop(); }

std::size_t Executor::add_input(const QoS& qos, ErasedHandler handler) {
  inputs_.push_back(Input{qos, std::move(handler), {}, std::make_unique<InputCounters>()});
  return inputs_.size() - 1;
}

std::size_t Executor::add_timer(std::function<void()> handler) {
  timers_.push_back(Timer{std::move(handler), false});
  return timers_.size() - 1;
}

void Executor::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) return;
  running_ = true;
  accepting_ = true;
  thread_ = std::thread([this] { loop(); });
}

void Executor::close_inputs() {
  std::lock_guard<std::mutex> lock(mutex_);
  accepting_ = false;
}

void Executor::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    running_ = false;
    accepting_ = false;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::unique_lock<std::mutex> lock(mutex_);
  // A handler running inline on another thread finishes first.
  idle_.wait(lock, [this] { return !busy_; });
  queue_.clear();
  for (Input& input : inputs_) input.pending.clear();
  idle_.notify_all();
}

void Executor::post_message(std::size_t index, const ErasedMessage& message) {
  std::unique_lock<std::mutex> lock(mutex_);
  Input& input = inputs_[index];
  input.counters->received.fetch_add(1, std::memory_order_relaxed);
  if (!accepting_ || failed_) return;
  work_accepted_.fetch_add(1);
  if (input.qos.run_inline && inline_allowed_ && queue_.empty() && !busy_) {
    run_inline(lock, input, message);
    return;
  }
  const std::size_t limit =
      input.qos.when_busy == WhenBusy::kKeepLatest ? 1 : std::max<uint32_t>(1, input.qos.depth);
  if (input.pending.size() >= limit) {
    // The oldest unhandled message makes room; its queued work item stays
    // and will take the next message in line.
    input.pending.pop_front();
    input.counters->dropped.fetch_add(1, std::memory_order_relaxed);
    input.pending.push_back(message);
    return;
  }
  input.pending.push_back(message);
  queue_.push_back(Work{Work::kInput, index, {}});
  lock.unlock();
  wake_.notify_one();
}

void Executor::run_inline(std::unique_lock<std::mutex>& lock, Input& input,
                          const ErasedMessage& message) {
  // busy_ keeps the executor thread (and any other inline caller) off until
  // this handler returns: one handler at a time, as on the executor thread.
  busy_ = true;
  lock.unlock();
  run([&input, &message] { input.handler(message); }, FailedWork::kInput,
      static_cast<std::size_t>(&input - inputs_.data()));
  lock.lock();
  busy_ = false;
  // Work posted meanwhile waited for this handler (loop()'s predicate).
  if (!queue_.empty()) wake_.notify_one();
  // Notified with the lock held: stop() may return (and the executor be
  // destroyed) as soon as it can see busy_ false.
  if (queue_.empty() || failed_) idle_.notify_all();
}

void Executor::post_timer(std::size_t index) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!accepting_ || failed_) return;
    Timer& timer = timers_[index];
    if (timer.pending) {
      missed_timer_ticks_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    work_accepted_.fetch_add(1);
    timer.pending = true;
    queue_.push_back(Work{Work::kTimer, index, {}});
  }
  wake_.notify_one();
}

void Executor::post_task(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    work_accepted_.fetch_add(1);
    queue_.push_back(Work{Work::kTask, 0, std::move(task)});
  }
  wake_.notify_one();
}

void Executor::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !running_ || failed_ || (queue_.empty() && !busy_); });
}

void Executor::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // While a handler runs inline on another thread (busy_), queued work waits.
    wake_.wait(lock, [this] { return !running_ || (!queue_.empty() && !busy_); });
    if (!running_) break;
    Work work = std::move(queue_.front());
    queue_.pop_front();
    std::function<void()> body;
    FailedWork::Kind kind = FailedWork::kTask;
    if (work.kind == Work::kInput) {
      kind = FailedWork::kInput;
      Input& input = inputs_[work.index];
      // One work item per pending message: a drop replaces a message in
      // place and queues no new item (post_message).
      assert(!input.pending.empty());
      ErasedMessage message = std::move(input.pending.front());
      input.pending.pop_front();
      body = [&input, message = std::move(message)] { input.handler(message); };
    } else if (work.kind == Work::kTimer) {
      kind = FailedWork::kTimer;
      timers_[work.index].pending = false;
      body = timers_[work.index].handler;
    } else {
      body = std::move(work.task);
    }
    busy_ = true;
    lock.unlock();
    run(body, kind, work.index);
    lock.lock();
    busy_ = false;
    if (queue_.empty() || failed_) idle_.notify_all();
    if (failed_) break;
  }
}

namespace {
std::string demangled(const char* name) {
  int status = 0;
  char* text = abi::__cxa_demangle(name, nullptr, nullptr, &status);
  std::string out = status == 0 && text != nullptr ? text : name;
  std::free(text);
  return out;
}
}  // namespace

void Executor::run(const std::function<void()>& body, FailedWork::Kind kind, std::size_t index) {
  const auto start = std::chrono::steady_clock::now();
  try {
    body();
  } catch (const std::exception& error) {
    failed_work_ = FailedWork{kind, index, demangled(typeid(error).name())};
    failed_ = true;
    on_failure_(error.what());
  } catch (...) {
    failed_work_ = FailedWork{kind, index, "an exception of unknown type"};
    failed_ = true;
    on_failure_("unknown exception");
  }
  latency_.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace flisp::core::runtime

namespace flisp::core::runtime {

double Executor::thread_cpu_seconds() const {
  clockid_t cpu_clock;
  timespec time{};
  if (!thread_.joinable() ||
      pthread_getcpuclockid(const_cast<std::thread&>(thread_).native_handle(), &cpu_clock) != 0 ||
      clock_gettime(cpu_clock, &time) != 0) {
    return 0.0;
  }
  return static_cast<double>(time.tv_sec) + static_cast<double>(time.tv_nsec) * 1e-9;
}

}  // namespace flisp::core::runtime

#include "core/runtime/timer_scheduler.h"

#include <chrono>

namespace flisp::core::runtime {

namespace {
TimeNs steady_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

void TimerScheduler::add(TimeNs period_ns, std::function<void()> fire) {
  entries_.push_back(Entry{period_ns, std::move(fire)});
}

TimeNs TimerScheduler::next_after(const Entry& entry, TimeNs now) {
  // The first due time after `now` on the timer's grid.
  const TimeNs periods = (now - entry.next_due) / entry.period_ns + 1;
  return entry.next_due + periods * entry.period_ns;
}

void TimerScheduler::start_real_time() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    const TimeNs now = steady_now();
    for (Entry& entry : entries_) entry.next_due = now + entry.period_ns;
  }
  if (!entries_.empty()) thread_ = std::thread([this] { real_time_loop(); });
}

void TimerScheduler::real_time_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (running_) {
    TimeNs earliest = entries_.front().next_due;
    for (const Entry& entry : entries_) earliest = std::min(earliest, entry.next_due);
    const auto deadline = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(earliest));
    if (wake_.wait_until(lock, deadline, [this] { return !running_; })) break;
    const TimeNs now = steady_now();
    for (Entry& entry : entries_) {
      if (entry.next_due <= now) {
        entry.fire();
        entry.next_due = next_after(entry, now);
      }
    }
  }
}

void TimerScheduler::advance_to(TimeNs now) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Entry& entry : entries_) {
    if (entry.next_due < 0) {
      entry.next_due = now + entry.period_ns;
    } else if (entry.next_due <= now) {
      entry.fire();
      entry.next_due = next_after(entry, now);
    }
  }
}

void TimerScheduler::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

TimerScheduler::~TimerScheduler() { stop(); }

}  // namespace flisp::core::runtime

// Fires each component timer at its period: against the steady clock in real
// time, or on each simulated tick (once per tick when due; missed periods are
// skipped, not replayed, so a slow handler cannot build a backlog).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/clock.h"

namespace flisp::core::runtime {

class TimerScheduler {
 public:
  /// `fire` posts the timer's work to its component's executor.
  void add(TimeNs period_ns, std::function<void()> fire);

  /// Real time: starts a thread that fires timers until stop().
  void start_real_time();
  /// Simulated time: fires every timer due at `now`; first call sets the phase.
  void advance_to(TimeNs now);
  void stop();
  ~TimerScheduler();

 private:
  struct Entry {
    TimeNs period_ns;
    std::function<void()> fire;
    TimeNs next_due = -1;  // -1: not yet phased
  };
  void real_time_loop();
  static TimeNs next_after(const Entry& entry, TimeNs now);

  std::vector<Entry> entries_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;
  std::thread thread_;
};

}  // namespace flisp::core::runtime

// Lock-step delivery order. A sample published at simulated time t reaches
// this process's components only once the process has queued its own timers
// of the tick at t (open(t)): every executor then runs a step's timers before
// any sample of that step, so a timer sees exactly the samples of earlier
// steps. Without the gate that is a race, of another kind in one process (an
// executor that starts early publishes before a later one's timer is queued)
// than across processes (a sample overtakes the tick that caused it), so runs
// would differ from each other and one process from many.
#pragma once

#include <functional>
#include <mutex>
#include <vector>

#include "core/clock.h"

namespace flisp::core::runtime {

class StepGate {
 public:
  using Delivery = std::function<void()>;

  /// Runs `deliver` now when the step at `published_at` is open, else keeps it
  /// for open(). Thread-safe.
  void pass(TimeNs published_at, Delivery deliver);
  /// The timers of the tick at `now` are queued: runs what was kept for it or
  /// earlier, in the order it came, before any delivery that pass() lets
  /// through from now on. Those run under the gate's lock, so a delivery only
  /// queues work (TopicBus posts to executors) and never publishes.
  void open(TimeNs now);

 private:
  struct Held {
    TimeNs published_at;
    Delivery deliver;
  };
  std::mutex mutex_;
  TimeNs open_ = 0;  // before the first tick the simulated clock reads 0
  std::vector<Held> held_;
};

}  // namespace flisp::core::runtime

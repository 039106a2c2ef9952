// The clock of a process: system time, or the time of the last ClockTick.
#pragma once

#include <atomic>

#include "core/clock.h"

namespace flisp::core::runtime {

class ProcessClock : public Clock {
 public:
  explicit ProcessClock(ClockMode mode) : mode_(mode) {}
  TimeNs now() const override;
  ClockMode mode() const override { return mode_; }
  /// Simulated modes: the time of the latest tick.
  void set_simulated_now(TimeNs now) { simulated_now_.store(now); }

 private:
  ClockMode mode_;
  std::atomic<TimeNs> simulated_now_{0};
};

}  // namespace flisp::core::runtime

// The clock of a process: system time, or the time of the last ClockTick.
#pragma once

#include <atomic>
#include <string>

#include "core/clock.h"

namespace flisp::core::runtime {

/// Test only: FLISP_TEST_CLOCK_OFFSET_S=SECONDS shifts a process's system
/// time by that much, as if its host's clock were off (the clock-skew tests
/// run two such processes on one machine). Never set it in the field.
constexpr const char* kTestClockOffsetVariable = "FLISP_TEST_CLOCK_OFFSET_S";

/// The offset the variable gives [ns], 0 when unset; throws std::runtime_error
/// naming the variable and its value when that is not a number of seconds.
TimeNs test_clock_offset_from_environment();

class ProcessClock : public Clock {
 public:
  explicit ProcessClock(ClockMode mode, TimeNs test_offset_ns = 0)
      : mode_(mode), test_offset_ns_(test_offset_ns) {}
  TimeNs now() const override;
  ClockMode mode() const override { return mode_; }
  /// Simulated modes: the time of the latest tick.
  void set_simulated_now(TimeNs now) { simulated_now_.store(now); }
  /// This host's system time (plus the test offset) in every mode: what the
  /// source timestamps of the process's health samples carry, and what the
  /// clock-skew check compares other processes' with.
  TimeNs system_now() const;
  TimeNs test_offset_ns() const { return test_offset_ns_; }

 private:
  ClockMode mode_;
  TimeNs test_offset_ns_;
  std::atomic<TimeNs> simulated_now_{0};
};

}  // namespace flisp::core::runtime

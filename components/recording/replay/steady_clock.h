// The player's clock for `flisp replay`: monotonic time, so a system clock
// step (NTP) does not make the replay jump or stall.
#pragma once

#include <chrono>

#include "core/clock.h"

namespace flisp::recording::replay {

class SteadyClock : public core::Clock {
 public:
  core::TimeNs now() const override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  core::ClockMode mode() const override { return core::ClockMode::kReal; }
};

}  // namespace flisp::recording::replay

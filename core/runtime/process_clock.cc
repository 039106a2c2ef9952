#include "core/runtime/process_clock.h"

#include <chrono>

namespace flisp::core::runtime {

TimeNs ProcessClock::now() const {
  if (mode_ != ClockMode::kReal) return simulated_now_.load();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace flisp::core::runtime

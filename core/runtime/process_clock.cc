#include "core/runtime/process_clock.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace flisp::core::runtime {

TimeNs test_clock_offset_from_environment() {
  const char* text = std::getenv(kTestClockOffsetVariable);
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(seconds) || std::abs(seconds) > 1e6) {
    throw std::runtime_error(std::string(kTestClockOffsetVariable) + "='" + text +
                             "' is not a number of seconds (within +-1e6); it is test-only, "
                             "unset it");
  }
  return seconds_to_ns(seconds);
}

TimeNs ProcessClock::system_now() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
             .count() +
         test_offset_ns_;
}

TimeNs ProcessClock::now() const {
  if (mode_ != ClockMode::kReal) return simulated_now_.load();
  return system_now();
}

}  // namespace flisp::core::runtime

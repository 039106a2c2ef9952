// The time a component sees: real time in the field, simulated time in tests
// and in simulation. Components only read it; the runtime drives it.
#pragma once

#include <cstdint>

namespace flisp::msg {
class Time;
}

namespace flisp::core {

/// Nanoseconds since the clock's epoch (UNIX epoch for real time).
using TimeNs = int64_t;

constexpr TimeNs seconds_to_ns(double seconds) { return static_cast<TimeNs>(seconds * 1e9); }
constexpr double ns_to_seconds(TimeNs ns) { return static_cast<double>(ns) * 1e-9; }

/// Conversions to and from the IDL time stamp.
msg::Time to_msg_time(TimeNs ns);
TimeNs from_msg_time(const msg::Time& time);

enum class ClockMode {
  kReal,      ///< system time
  kSimulated, ///< time of the last tick on the clock topic
  kLockstep,  ///< simulated, and each tick is acknowledged once all work due is done
};

class Clock {
 public:
  virtual ~Clock() = default;
  /// Current time; for simulated clocks 0 until the first tick arrives.
  virtual TimeNs now() const = 0;
  virtual ClockMode mode() const = 0;
  double now_seconds() const { return ns_to_seconds(now()); }
};

}  // namespace flisp::core

#include "core/clock.h"

#include "flisp/msg/header.h"

namespace flisp::core {

msg::Time to_msg_time(TimeNs ns) {
  msg::Time time;
  TimeNs sec = ns / 1000000000;
  TimeNs nsec = ns % 1000000000;
  if (nsec < 0) {  // floor division, so nanosec stays in [0, 1e9)
    nsec += 1000000000;
    sec -= 1;
  }
  time.sec(static_cast<int32_t>(sec));
  time.nanosec(static_cast<uint32_t>(nsec));
  return time;
}

TimeNs from_msg_time(const msg::Time& time) {
  return static_cast<TimeNs>(time.sec()) * 1000000000 + static_cast<TimeNs>(time.nanosec());
}

}  // namespace flisp::core

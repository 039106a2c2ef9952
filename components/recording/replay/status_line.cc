#include "components/recording/replay/status_line.h"

#include <cstdio>

namespace flisp::recording::replay {

std::string format_status(const PlayerStatus& status, bool looping) {
  const char* state = status.finished ? "done" : status.paused ? "paused" : "playing";
  const double position_s =
      status.messages > 0 ? core::ns_to_seconds(status.last_log_time_ns - status.recording_start_ns) : 0.0;
  const double end_s = core::ns_to_seconds(status.window_end_ns - status.recording_start_ns);
  char text[200];
  std::snprintf(text, sizeof text, "%-7s %8.2f / %.2f s  %5.1f %%  rate %gx", state, position_s, end_s,
                100.0 * status.progress, status.rate);
  std::string line = text;
  if (looping) line += "  loop " + std::to_string(status.loops_completed + 1);
  std::snprintf(text, sizeof text, "  %llu msgs  lag %.0f ms",
                static_cast<unsigned long long>(status.messages), core::ns_to_seconds(status.lag_ns) * 1e3);
  return line + text;
}

}  // namespace flisp::recording::replay

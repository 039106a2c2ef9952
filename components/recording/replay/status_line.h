// The one-line status `flisp replay` keeps on the terminal.
#pragma once

#include <string>

#include "components/recording/replay/player.h"

namespace flisp::recording::replay {

/// e.g. "playing   12.30 / 350.00 s   3.5 %  rate 1x  loop 2  1234 msgs  lag 3 ms":
/// the state (playing, paused, done), the last message's log time from the
/// recording's first message and the window's end, progress through the
/// window, rate, passes completed (when looping), messages, and lag.
std::string format_status(const PlayerStatus& status, bool looping);

}  // namespace flisp::recording::replay

// The keys of `flisp replay` and the terminal mode that reads them one at a
// time: space pauses and resumes, `s` plays one message (pausing first), `q`
// (or Ctrl-C typed in raw mode) quits.
#pragma once

#include <termios.h>

namespace flisp::recording::replay {

class Player;

enum class KeyResult { kContinue, kQuit };

/// Applies `key` to `player`; other keys are ignored.
KeyResult apply_key(char key, Player& player);

/// Puts the terminal on `fd` into raw mode (no line buffering, no echo, no
/// signals from keys: Ctrl-C arrives as a key) while it lives, when `fd` is a
/// terminal; restores the saved mode in the destructor. Callers handle
/// SIGINT/SIGTERM by returning normally (apps/flisp/signals.h), so the
/// destructor also runs on those signals.
class RawTerminal {
 public:
  explicit RawTerminal(int fd);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  /// Whether `fd` is a terminal now in raw mode (keys are read).
  bool active() const { return active_; }

 private:
  int fd_;
  bool active_ = false;
  termios saved_{};
};

}  // namespace flisp::recording::replay

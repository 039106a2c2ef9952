#include "components/recording/replay/keyboard.h"

#include <unistd.h>

#include "components/recording/replay/player.h"

namespace flisp::recording::replay {

namespace {
constexpr char kCtrlC = 0x03;
}  // namespace

KeyResult apply_key(char key, Player& player) {
  switch (key) {
    case ' ':
      player.toggle_pause();
      return KeyResult::kContinue;
    case 's':
      player.step();
      return KeyResult::kContinue;
    case 'q':
    case kCtrlC:
      return KeyResult::kQuit;
    default:
      return KeyResult::kContinue;
  }
}

RawTerminal::RawTerminal(int fd) : fd_(fd) {
  if (!isatty(fd_) || tcgetattr(fd_, &saved_) != 0) return;
  termios raw = saved_;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG));
  raw.c_cc[VMIN] = 1;
  raw.c_cc[VTIME] = 0;
  active_ = tcsetattr(fd_, TCSANOW, &raw) == 0;
}

RawTerminal::~RawTerminal() {
  if (active_) tcsetattr(fd_, TCSANOW, &saved_);
}

}  // namespace flisp::recording::replay

#include "components/mission_monitor/component/terminal.h"

#include <sys/ioctl.h>
#include <unistd.h>

namespace flisp::mission {

bool stdout_is_terminal() { return isatty(STDOUT_FILENO) == 1; }

std::size_t stdout_columns() {
  winsize size{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) != 0) return 0;
  return size.ws_col;
}

}  // namespace flisp::mission

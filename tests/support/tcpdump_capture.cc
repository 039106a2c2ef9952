#include "tests/support/tcpdump_capture.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace flisp::test {

TcpdumpCapture::TcpdumpCapture(const std::string& path, const std::string& filter)
    : log_(path + ".log") {
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    if (std::freopen(log_.c_str(), "w", stderr) == nullptr) std::_Exit(126);
    // --immediate-mode: packets reach the file at once, not when a kernel
    // buffer block fills or times out (they would be lost at SIGINT).
    ::execlp("tcpdump", "tcpdump", "--immediate-mode", "-i", "lo", "-U", "-n", "-s", "0", "-w",
             path.c_str(), filter.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
}

TcpdumpCapture::~TcpdumpCapture() {
  if (pid_ > 0) stop();
  std::remove(log_.c_str());
}

std::string TcpdumpCapture::log() const {
  std::ifstream in(log_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool TcpdumpCapture::wait_listening(std::chrono::seconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (log().find("listening on lo") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int TcpdumpCapture::stop() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGINT);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace flisp::test

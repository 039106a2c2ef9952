#include "apps/flisp/signals.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <mutex>

namespace flisp::apps {

namespace {
sigset_t stop_signal_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sigaddset(&set, SIGUSR2);  // the destructor's wake-up of the signal thread
  return set;
}
std::mutex handler_mutex;
std::function<void(int)> handler;
int pending_signal = 0;  // arrived before a handler was set
}  // namespace

StopSignals::StopSignals() {
  // A reader of our output that goes away (a killed `flisp launch`) must not
  // kill us before we delete our DDS participant: write errors are handled.
  signal(SIGPIPE, SIG_IGN);
  const sigset_t set = stop_signal_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([] {
    const sigset_t waited = stop_signal_set();
    while (true) {
      int signal_number = 0;
      if (sigwait(&waited, &signal_number) != 0) continue;
      if (signal_number == SIGUSR2) return;
      std::lock_guard<std::mutex> lock(handler_mutex);
      if (handler) {
        handler(signal_number);
      } else {
        pending_signal = signal_number;
      }
    }
  });
}

StopSignals::~StopSignals() {
  {
    std::lock_guard<std::mutex> lock(handler_mutex);
    handler = nullptr;
  }
  pthread_kill(thread_.native_handle(), SIGUSR2);
  thread_.join();
}

void StopSignals::on_signal(std::function<void(int)> new_handler) {
  std::lock_guard<std::mutex> lock(handler_mutex);
  handler = std::move(new_handler);
  if (pending_signal != 0 && handler) {
    handler(pending_signal);
    pending_signal = 0;
  }
}

}  // namespace flisp::apps

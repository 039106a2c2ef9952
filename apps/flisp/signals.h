// SIGINT/SIGTERM handling for long-running commands: blocks both in every
// thread (construct before starting any) and delivers them to a callback on a
// dedicated thread, where it is safe to lock and notify.
#pragma once

#include <functional>
#include <thread>

namespace flisp::apps {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  /// `handler(signal)` runs on the signal thread for each SIGINT/SIGTERM/SIGHUP;
  /// a signal that arrived before the handler was set is delivered at once.
  /// Also ignores SIGPIPE.
  void on_signal(std::function<void(int)> handler);

 private:
  std::thread thread_;
};

}  // namespace flisp::apps

// A handler that blocks until the test releases it, so that work piles up
// behind it (executor tests).
#pragma once

#include <condition_variable>
#include <mutex>

namespace flisp::test {

struct BlockingGate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  bool entered = false;

  /// Called by the handler: says it entered, then blocks until release().
  void wait() {
    std::unique_lock<std::mutex> lock(mutex);
    entered = true;
    cv.notify_all();
    cv.wait(lock, [this] { return open; });
  }
  /// Blocks until a handler is inside wait().
  void wait_entered() {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock, [this] { return entered; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex);
    open = true;
    cv.notify_all();
  }
};

}  // namespace flisp::test

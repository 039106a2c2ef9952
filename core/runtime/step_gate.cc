#include "core/runtime/step_gate.h"

#include <algorithm>

namespace flisp::core::runtime {

void StepGate::pass(TimeNs published_at, Delivery deliver) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (published_at > open_) {
      held_.push_back(Held{published_at, std::move(deliver)});
      return;
    }
  }
  // Outside the lock: open() has run everything kept before it let this through.
  deliver();
}

void StepGate::open(TimeNs now) {
  std::lock_guard<std::mutex> lock(mutex_);
  open_ = now;
  // Under the lock, so that a pass() let through by the new time waits for these.
  const auto later = std::stable_partition(
      held_.begin(), held_.end(), [now](const Held& held) { return held.published_at <= now; });
  for (auto it = held_.begin(); it != later; ++it) it->deliver();
  held_.erase(held_.begin(), later);
}

}  // namespace flisp::core::runtime

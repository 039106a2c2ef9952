// The last few messages of an input, kept in stamp order, for components that
// sample a stream at their own times (a simulated sensor reading the vehicle's
// pose at each scan, a vehicle model reading the latest command each step).
//
// Why "strictly before": in simulated and lock-step time, every timer due at a
// tick fires on its own component's executor, so whether a message stamped at
// that same tick has already arrived is a race. A component that uses only
// messages stamped before its own time sees the same inputs on every run (the
// lock-step barrier guarantees that everything from earlier steps arrived),
// which is what makes a seeded simulation repeat exactly.
#pragma once

#include <cstddef>
#include <deque>
#include <iterator>
#include <memory>

#include "core/input_sync.h"

namespace flisp::core {

template <class T>
class StampedHistory {
 public:
  using Ptr = std::shared_ptr<const T>;

  explicit StampedHistory(std::size_t capacity = 16) : capacity_(capacity < 2 ? 2 : capacity) {}

  /// Inserts by header stamp (late arrivals find their place); the oldest goes
  /// when full.
  void add(const Ptr& message) {
    auto it = messages_.end();
    while (it != messages_.begin() && stamp_of(**std::prev(it)) > stamp_of(*message)) --it;
    messages_.insert(it, message);
    if (messages_.size() > capacity_) messages_.pop_front();
  }

  /// The newest message stamped strictly before `time`, or null.
  Ptr latest_before(TimeNs time) const {
    for (auto it = messages_.rbegin(); it != messages_.rend(); ++it) {
      if (stamp_of(**it) < time) return *it;
    }
    return nullptr;
  }

  bool empty() const { return messages_.empty(); }
  std::size_t size() const { return messages_.size(); }

 private:
  std::size_t capacity_;
  std::deque<Ptr> messages_;
};

}  // namespace flisp::core

// The message of a StampedHistory stamped nearest a given time, among those a
// component may use at its own time (stamped before it, core/stamped_history.h).
#pragma once

#include "core/stamped_history.h"

namespace flisp::control {

/// Nearest `stamp` among the messages stamped before `before`; null when none is.
template <class T>
typename core::StampedHistory<T>::Ptr nearest_before(const core::StampedHistory<T>& history,
                                                     core::TimeNs stamp, core::TimeNs before) {
  auto best = history.latest_before(before);
  // Walk back from the newest: stamps after `stamp` get nearer, the first at
  // or before it is the last candidate.
  while (best && core::stamp_of(*best) > stamp) {
    const auto older = history.latest_before(core::stamp_of(*best));
    if (!older || stamp - core::stamp_of(*older) >= core::stamp_of(*best) - stamp) break;
    best = older;
  }
  return best;
}

}  // namespace flisp::control

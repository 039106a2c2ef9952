// Multi-input handlers: pairing of messages from several inputs.
//
// NearestStampSync pairs each message of a primary input (e.g. LiDAR clouds)
// with the secondary message (e.g. IMU samples) nearest to it in header stamp,
// within a tolerance: approximate-time synchronisation. A primary waits until
// a secondary stamped at or after it has arrived (so the nearest one is
// known), or until more than `max_pending` primaries wait.
//
// LatestOfEach calls its handler with the latest message of every input each
// time one arrives, once every input has delivered at least one.
//
// Both are plain single-threaded logic: Component runs them on its executor.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "core/clock.h"
#include "flisp/msg/header.h"

namespace flisp::core {

template <class T>
TimeNs stamp_of(const T& message) {
  return from_msg_time(message.header().stamp());
}

template <class Primary, class Secondary>
class NearestStampSync {
 public:
  using PrimaryPtr = std::shared_ptr<const Primary>;
  using SecondaryPtr = std::shared_ptr<const Secondary>;
  using Handler = std::function<void(const PrimaryPtr&, const SecondaryPtr&)>;

  /// tolerance_ns: largest |stamp difference| accepted; secondary_history: how
  /// many secondary messages are kept; max_pending: primaries waiting at most.
  NearestStampSync(TimeNs tolerance_ns, std::size_t secondary_history, std::size_t max_pending,
                   Handler handler)
      : tolerance_ns_(tolerance_ns),
        secondary_history_(std::max<std::size_t>(2, secondary_history)),
        max_pending_(std::max<std::size_t>(1, max_pending)),
        handler_(std::move(handler)) {}

  void add_primary(const PrimaryPtr& primary) {
    pending_.push_back(primary);
    resolve();
  }

  void add_secondary(const SecondaryPtr& secondary) {
    // Keep stamp order even if a sample arrives late.
    auto it = secondaries_.end();
    while (it != secondaries_.begin() && stamp_of(**std::prev(it)) > stamp_of(*secondary)) --it;
    secondaries_.insert(it, secondary);
    if (secondaries_.size() > secondary_history_) secondaries_.pop_front();
    resolve();
  }

  /// Primaries discarded because no secondary was within the tolerance.
  uint64_t unmatched() const { return unmatched_; }
  std::size_t pending() const { return pending_.size(); }
  /// Removes the primaries still waiting for a secondary and returns them, oldest
  /// first (a consumer that goes on without the secondary stream).
  std::vector<PrimaryPtr> take_pending() {
    std::vector<PrimaryPtr> taken(pending_.begin(), pending_.end());
    pending_.clear();
    return taken;
  }

 private:
  void resolve() {
    while (!pending_.empty()) {
      const TimeNs stamp = stamp_of(*pending_.front());
      const bool bracketed =
          !secondaries_.empty() && stamp_of(*secondaries_.back()) >= stamp;
      if (!bracketed && pending_.size() <= max_pending_) return;
      PrimaryPtr primary = std::move(pending_.front());
      pending_.pop_front();
      const SecondaryPtr best = nearest(stamp);
      if (best) {
        handler_(primary, best);
      } else {
        ++unmatched_;
      }
    }
  }

  SecondaryPtr nearest(TimeNs stamp) const {
    SecondaryPtr best;
    TimeNs best_gap = tolerance_ns_;
    for (const SecondaryPtr& candidate : secondaries_) {
      const TimeNs gap = std::abs(stamp_of(*candidate) - stamp);
      if (gap <= best_gap) {
        best_gap = gap;
        best = candidate;
      }
    }
    return best;
  }

  TimeNs tolerance_ns_;
  std::size_t secondary_history_;
  std::size_t max_pending_;
  Handler handler_;
  std::deque<PrimaryPtr> pending_;
  std::deque<SecondaryPtr> secondaries_;
  uint64_t unmatched_ = 0;
};

template <class... Ts>
class LatestOfEach {
 public:
  using Handler = std::function<void(const std::shared_ptr<const Ts>&...)>;
  explicit LatestOfEach(Handler handler) : handler_(std::move(handler)) {}

  /// Stores the newest message of input I and calls the handler if all are set.
  template <std::size_t I, class T>
  void set(const std::shared_ptr<const T>& message) {
    std::get<I>(latest_) = message;
    std::apply(
        [this](const auto&... latest) {
          if ((... && static_cast<bool>(latest))) handler_(latest...);
        },
        latest_);
  }

 private:
  Handler handler_;
  std::tuple<std::shared_ptr<const Ts>...> latest_;
};

}  // namespace flisp::core

// uav/flisp_planner's optional third input: the UGV planner's tunnel centreline,
// published with each UGV path under the same stamp, possibly just after it (or,
// between processes, just before). Each UGV path (with the cloud paired to it)
// is handed on with the centreline of its stamp, or without one:
//  - its centreline among the last few that came: at once;
//  - not yet, while centrelines come: the path waits until its centreline
//    arrives, or until a later centreline or UGV path shows that it will not
//    (then without, one frame late);
//  - not yet, and no centreline ever came, or kMaxMisses paths in a row waited
//    in vain (not connected, or the stream stopped): at once, without, so that a
//    missing input delays no path; the next centreline to come makes paths wait
//    again.
// Plain single-threaded logic: the component runs it on its executor.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "core/input_sync.h"
#include "flisp/msg/path.h"

namespace flisp::uav {

/// Why a UGV path was handed on without a centreline.
enum class CentrelineMiss {
  none,        ///< it has its centreline
  not_seen,    ///< no centreline came, or none for the last paths (not connected?)
  lost,        ///< centrelines come, but not this path's
};

template <class Payload>
class CentrelineWait {
 public:
  using Centreline = std::shared_ptr<const msg::Path>;
  /// `centreline` is null unless `miss` is none.
  using Handler =
      std::function<void(const Payload& payload, const Centreline& centreline, CentrelineMiss miss)>;

  /// tolerance_ns: largest |UGV path stamp - centreline stamp| of a match;
  /// history: centrelines kept to be found by a later path.
  CentrelineWait(core::TimeNs tolerance_ns, std::size_t history, Handler handler)
      : tolerance_ns_(tolerance_ns), history_(history < 1 ? 1 : history), handler_(std::move(handler)) {}

  /// A UGV path stamped `stamp`, with what goes with it.
  void add_path(core::TimeNs stamp, Payload payload) {
    if (pending_) flush();
    if (const Centreline match = take(stamp)) {
      misses_ = 0;
      return handler_(payload, match, CentrelineMiss::none);
    }
    if (seen_ && misses_ < kMaxMisses) {
      pending_.emplace(stamp, std::move(payload));
      return;
    }
    handler_(payload, nullptr, CentrelineMiss::not_seen);
  }

  void add_centreline(const Centreline& centreline) {
    const core::TimeNs stamp = core::stamp_of(*centreline);
    if (pending_ && std::abs(stamp - pending_->first) <= tolerance_ns_) {
      Payload payload = std::move(pending_->second);
      pending_.reset();
      handler_(payload, centreline, CentrelineMiss::none);
    } else {
      // A later centreline: the waiting path's will not come.
      if (pending_ && stamp > pending_->first) flush();
      centrelines_.push_back(centreline);
      if (centrelines_.size() > history_) centrelines_.pop_front();
    }
    seen_ = true;  // centrelines come: a path without one waits for it
    misses_ = 0;
  }

  bool waiting() const { return pending_.has_value(); }

 private:
  // Paths in a row whose centreline did not come, after which paths no longer wait.
  static constexpr int kMaxMisses = 3;

  void flush() {
    Payload payload = std::move(pending_->second);
    pending_.reset();
    ++misses_;
    handler_(payload, nullptr, CentrelineMiss::lost);
  }

  // The kept centreline of `stamp`, removed from the history; null if none.
  Centreline take(core::TimeNs stamp) {
    for (auto it = centrelines_.begin(); it != centrelines_.end(); ++it) {
      if (std::abs(core::stamp_of(**it) - stamp) > tolerance_ns_) continue;
      Centreline found = *it;
      centrelines_.erase(it);
      return found;
    }
    return nullptr;
  }

  core::TimeNs tolerance_ns_;
  std::size_t history_;
  Handler handler_;
  std::deque<Centreline> centrelines_;
  std::optional<std::pair<core::TimeNs, Payload>> pending_;
  bool seen_ = false;  // a centreline has come
  int misses_ = 0;     // paths in a row handed on without theirs since one came
};

}  // namespace flisp::uav

// What one planner reported, status by status: how many cycles ended in each
// state, the success rate, and the planning time (latency) of each cycle.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "components/mission_monitor/sample_stats.h"

namespace flisp::mission {

/// The planner's verdict on one cycle (PlannerStatus.state, idl/planner_status.idl).
enum class CycleState { kOk, kDegraded, kStaleInput, kFailed, kStopped, kInvalidInput };
constexpr std::size_t kCycleStates = 6;

/// "OK", "DEGRADED", "STALE_INPUT", "FAILED", "STOPPED", "INVALID_INPUT".
const char* to_string(CycleState state);
/// OK and DEGRADED: the planner produced a path the vehicle may follow.
bool is_success(CycleState state);

class PlannerCycles {
 public:
  /// One status: its state, the cycle's total planning time [s] and reason.
  /// STALE_INPUT statuses come from the planner's timer, not from a planning
  /// cycle (their time is 0): they count as cycles but not as latency samples.
  void add(CycleState state, double latency_s, const std::string& reason);

  std::size_t cycles() const { return cycles_; }
  std::size_t count(CycleState state) const { return counts_[static_cast<std::size_t>(state)]; }
  std::size_t successes() const;
  /// successes / cycles; NaN before the first status.
  double success_rate() const;
  /// Median, p99 and max of every cycle's latency [s].
  Percentiles latency() const { return percentiles(latencies_s_); }
  /// Median latency of the cycles since the last call [s] (NaN if none); starts a new window.
  double take_window_median_s();

  bool any() const { return cycles_ > 0; }
  CycleState last_state() const { return last_state_; }
  const std::string& last_reason() const { return last_reason_; }

 private:
  std::size_t cycles_ = 0;
  std::array<std::size_t, kCycleStates> counts_{};
  std::vector<double> latencies_s_;
  std::size_t window_start_ = 0;  // index into latencies_s_
  CycleState last_state_ = CycleState::kOk;
  std::string last_reason_;
};

}  // namespace flisp::mission

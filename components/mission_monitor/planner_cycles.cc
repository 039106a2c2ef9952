#include "components/mission_monitor/planner_cycles.h"

#include <limits>

namespace flisp::mission {

const char* to_string(CycleState state) {
  switch (state) {
    case CycleState::kOk:
      return "OK";
    case CycleState::kDegraded:
      return "DEGRADED";
    case CycleState::kStaleInput:
      return "STALE_INPUT";
    case CycleState::kFailed:
      return "FAILED";
    case CycleState::kStopped:
      return "STOPPED";
    case CycleState::kInvalidInput:
      return "INVALID_INPUT";
  }
  return "?";
}

bool is_success(CycleState state) {
  return state == CycleState::kOk || state == CycleState::kDegraded;
}

void PlannerCycles::add(CycleState state, double latency_s, const std::string& reason) {
  ++cycles_;
  ++counts_[static_cast<std::size_t>(state)];
  if (state != CycleState::kStaleInput) latencies_s_.push_back(latency_s);
  last_state_ = state;
  last_reason_ = reason;
}

std::size_t PlannerCycles::successes() const {
  return count(CycleState::kOk) + count(CycleState::kDegraded);
}

double PlannerCycles::success_rate() const {
  return cycles_ == 0 ? std::numeric_limits<double>::quiet_NaN()
                      : static_cast<double>(successes()) / static_cast<double>(cycles_);
}

double PlannerCycles::take_window_median_s() {
  const std::vector<double> window(latencies_s_.begin() + static_cast<long>(window_start_),
                                   latencies_s_.end());
  window_start_ = latencies_s_.size();
  return percentile(window, 0.5);
}

}  // namespace flisp::mission

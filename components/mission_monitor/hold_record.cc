#include "components/mission_monitor/hold_record.h"

namespace flisp::mission {

void HoldRecord::add(double t_s, bool hold, const std::string& reason) {
  if (any_ && holding_) {
    hold_time_s_ += t_s - last_t_s_;
    if (episodes_ <= listed_) first_.back().duration_s = t_s - first_.back().start_s;
  }
  if (hold && (!any_ || !holding_)) {
    ++episodes_;
    if (episodes_ <= listed_) first_.push_back({t_s, 0.0, reason});
  }
  any_ = true;
  holding_ = hold;
  reason_ = hold ? reason : std::string();
  last_t_s_ = t_s;
}

}  // namespace flisp::mission

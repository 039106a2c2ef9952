#include "components/mission_monitor/cruise_speed.h"

namespace flisp::mission {

void CruiseSpeed::command(double t_s, bool hold) {
  if (switches_.empty() || switches_.back().hold != hold) switches_.push_back({t_s, hold});
}

void CruiseSpeed::speed(double t_s, double speed_mps) {
  // Later samples are no older: only the newest switch before this one matters.
  while (switches_.size() > 1 && switches_[1].t_s < t_s) switches_.pop_front();
  if (switches_.empty() || switches_.front().t_s >= t_s) return;  // nothing commanded before
  const Switch& state = switches_.front();
  if (!state.hold && t_s >= state.t_s + settle_s_) stats_.add(speed_mps);
}

}  // namespace flisp::mission

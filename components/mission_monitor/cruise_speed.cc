#include "components/mission_monitor/cruise_speed.h"

namespace flisp::mission {

void CruiseSpeed::command(double t_s, bool hold) {
  if (hold) {
    moving_since_s_ = std::numeric_limits<double>::infinity();
  } else if (holding_) {
    moving_since_s_ = t_s;
  }
  holding_ = hold;
}

void CruiseSpeed::speed(double t_s, double speed_mps) {
  if (!holding_ && t_s >= moving_since_s_ + settle_s_) stats_.add(speed_mps);
}

}  // namespace flisp::mission

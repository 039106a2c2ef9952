#include "components/mission_monitor/collision_log.h"

namespace flisp::mission {

void CollisionLog::add(const CollisionEvent& event) {
  ++counts_[static_cast<std::size_t>(event.vehicle)];
  if (first_.size() < listed_) first_.push_back(event);
  last_ = event;
}

}  // namespace flisp::mission

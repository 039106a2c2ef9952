#include "components/mavlink_bridge/link_monitor.h"

#include <sstream>

namespace flisp::mavlink_bridge {

void LinkMonitor::on_heartbeat(double now_s) {
  last_s_ = now_s;
  if (!alive_) {
    alive_ = true;
    change_ = "vehicle link up";
  }
}

bool LinkMonitor::update(double now_s) {
  if (!alive_ || !last_s_ || now_s - *last_s_ <= timeout_s_) return false;
  alive_ = false;
  std::ostringstream text;
  text.precision(2);
  text << std::fixed << "vehicle link lost: no HEARTBEAT for " << now_s - *last_s_ << " s (timeout " << timeout_s_ << " s)";
  change_ = text.str();
  return true;
}

std::optional<std::string> LinkMonitor::take_change() {
  std::optional<std::string> change;
  change.swap(change_);
  return change;
}

}  // namespace flisp::mavlink_bridge

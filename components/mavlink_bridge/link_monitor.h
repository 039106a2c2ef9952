// Is the vehicle there? Its HEARTBEATs (1 Hz from PX4) decide: the link is
// alive from the first one until none has come for timeout_s, then lost until
// the next. Changes are reported once each (take_change()).
#pragma once

#include <optional>
#include <string>

namespace flisp::mavlink_bridge {

class LinkMonitor {
 public:
  explicit LinkMonitor(double timeout_s) : timeout_s_(timeout_s) {}

  void on_heartbeat(double now_s);
  /// Checks the timeout; true when the link was just lost.
  bool update(double now_s);

  bool alive() const { return alive_; }
  /// Seconds since the last HEARTBEAT (-1: none yet).
  double heartbeat_age_s(double now_s) const { return last_s_ ? now_s - *last_s_ : -1.0; }
  /// "vehicle link up", "vehicle link lost: no HEARTBEAT for 3.0 s": once per change.
  std::optional<std::string> take_change();

 private:
  double timeout_s_;
  std::optional<double> last_s_;
  bool alive_ = false;
  std::optional<std::string> change_;
};

}  // namespace flisp::mavlink_bridge

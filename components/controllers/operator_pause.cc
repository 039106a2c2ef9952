#include "components/controllers/operator_pause.h"

#include <cmath>
#include <cstdio>

namespace flisp::control {

std::string OperatorPause::apply(const std::string& target, OperatorOrderKind kind, const std::string& source,
                                 const std::string& reason, double age_s) {
  if (kind == OperatorOrderKind::kOther) return "";
  if (!target.empty() && target != params_.vehicle) return "";
  const char* verb = kind == OperatorOrderKind::kPause ? "pause" : "resume";
  // A stamp from the future by more than the limit is a clock problem, not a fresh order.
  if (!(std::abs(age_s) <= params_.max_command_age_s)) {
    char text[64];
    std::snprintf(text, sizeof text, " (%.1f s old, limit %.1f s)", age_s, params_.max_command_age_s);
    return std::string("ignored the operator's ") + verb + " from " + source + text;
  }
  const bool pause = kind == OperatorOrderKind::kPause;
  if (pause == paused_) return "";
  paused_ = pause;
  if (pause) {
    reason_ = "operator pause (" + source + ")" + (reason.empty() ? "" : ": " + reason);
    return "paused by " + source + (reason.empty() ? "" : ": " + reason);
  }
  reason_.clear();
  return "resumed by " + source + (reason.empty() ? "" : ": " + reason);
}

}  // namespace flisp::control

#include "components/controllers/hold_decision.h"

#include <sstream>

namespace flisp::control {

std::string hold_reason(const FollowerInputs& inputs, const HoldLimits& limits) {
  std::ostringstream why;
  if (!inputs.state_age_s) return "no vehicle state received";
  if (*inputs.state_age_s > limits.state_timeout_s) {
    why << "vehicle state stale (" << *inputs.state_age_s << " s old)";
    return why.str();
  }
  if (!inputs.state_problem.empty()) return "vehicle state: " + inputs.state_problem;
  if (!inputs.path_age_s) return "no path received";
  if (!inputs.path_problem.empty()) return "path: " + inputs.path_problem;
  if (*inputs.path_age_s > limits.path_timeout_s) {
    why << "path stale (" << *inputs.path_age_s << " s old)";
    return why.str();
  }
  if (!inputs.have_trajectory) return "no trajectory (nothing left ahead on the path)";
  return "";
}

std::string hold_kind(const std::string& reason) {
  return reason.substr(0, reason.find(" ("));
}

}  // namespace flisp::control

// When a trajectory follower must stop instead of tracking: the inputs it
// needs are missing, stale or say stop. Shared by the UGV and UAV followers.
#pragma once

#include <optional>
#include <string>

namespace flisp::control {

struct FollowerInputs {
  std::optional<double> path_age_s;      ///< since the last path's stamp; none: never received
  std::string path_problem;              ///< non-empty: the last path was BLOCKED or INVALID (why)
  std::optional<double> state_age_s;     ///< since the last vehicle state's stamp
  bool have_trajectory = false;          ///< a usable trajectory exists
  std::string state_problem;             ///< non-empty: the fresh state cannot be used (why)
};

struct HoldLimits {
  double path_timeout_s = 1.0;
  double state_timeout_s = 0.5;
};

/// Empty: track; otherwise why the follower holds.
std::string hold_reason(const FollowerInputs& inputs, const HoldLimits& limits);

/// The reason without its measured detail ("vehicle state stale (0.55 s old)"
/// -> "vehicle state stale"): followers log a hold when its kind changes, not
/// each tick its age grows.
std::string hold_kind(const std::string& reason);

}  // namespace flisp::control

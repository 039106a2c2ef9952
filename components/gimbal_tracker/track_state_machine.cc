#include "components/gimbal_tracker/track_state_machine.h"

#include <limits>
#include <sstream>

namespace flisp::tracker {

const char* to_string(TrackState state) {
  switch (state) {
    case TrackState::kSearching: return "searching";
    case TrackState::kTracking: return "tracking";
    case TrackState::kCoasting: return "coasting";
    case TrackState::kLost: return "lost";
  }
  return "?";
}

void TrackStateMachine::fix(double t_s, bool from_camera) {
  const bool chained = has_fix_ && t_s - last_fix_s_ <= params_.confirm_window_s;
  if (from_camera) last_camera_fix_s_ = t_s;
  consecutive_ = chained ? consecutive_ + 1 : 1;
  has_fix_ = true;
  last_fix_s_ = t_s;
  const bool confirmed = consecutive_ >= params_.confirm_fixes;
  if (state_ == TrackState::kCoasting || (confirmed && state_ != TrackState::kTracking)) {
    state_ = TrackState::kTracking;
    reason_.clear();
  }
}

void TrackStateMachine::update(double t_s, double position_sigma_m) {
  if (!publishing()) return;
  const double since = time_since_fix(t_s);
  std::ostringstream why;
  if (position_sigma_m > params_.max_position_sigma_m) {
    why << "position std. dev. " << position_sigma_m << " m exceeds " << params_.max_position_sigma_m
        << " m after " << since << " s without a fix";
    state_ = TrackState::kLost;
  } else if (since > params_.max_coast_s) {
    why << "no camera or LiDAR fix for " << since << " s (coasting limit " << params_.max_coast_s
        << " s)";
    state_ = TrackState::kLost;
  } else if (t_s - last_camera_fix_s_ > params_.max_coast_s) {
    why << "no camera fix for " << t_s - last_camera_fix_s_ << " s (coasting limit "
        << params_.max_coast_s << " s), LiDAR alone";
    state_ = TrackState::kLost;
  } else if (since > params_.coast_after_s) {
    why << "coasting: no fix for " << since << " s";
    state_ = TrackState::kCoasting;
  } else {
    return;
  }
  reason_ = why.str();
  if (state_ == TrackState::kLost) consecutive_ = 0;
}

void TrackStateMachine::drop() {
  if (state_ != TrackState::kSearching) state_ = TrackState::kLost;
  consecutive_ = 0;
}

double TrackStateMachine::time_since_fix(double t_s) const {
  return has_fix_ ? t_s - last_fix_s_ : std::numeric_limits<double>::infinity();
}

}  // namespace flisp::tracker

// The track's state: searching (nothing yet), tracking (fresh fixes),
// coasting (prediction only, for a bounded time), lost; and the way back:
// `confirm_fixes` fixes in a row, each within `confirm_window_s` of the
// previous, make a new or lost track tracking again. Only the camera can tell
// the UAV from other things (the marker's id, the lit plate); LiDAR fixes
// keep a track fresh but not for ever: without a camera fix for
// `max_coast_s` the track is lost even if the LiDAR still finds a cluster.
#pragma once

#include <string>

namespace flisp::tracker {

enum class TrackState { kSearching, kTracking, kCoasting, kLost };

const char* to_string(TrackState state);

struct TrackStateParams {
  double coast_after_s = 0.3;  ///< no fix for this long: coasting
  double max_coast_s = 3.0;    ///< coasting longer than this: lost
  double max_position_sigma_m = 3.0;  ///< a prediction worse than this is lost too
  int confirm_fixes = 3;
  double confirm_window_s = 0.5;
};

class TrackStateMachine {
 public:
  explicit TrackStateMachine(const TrackStateParams& params) : params_(params) {}

  /// A measurement was accepted at t_s; `from_camera`: a camera's (identifying) one.
  void fix(double t_s, bool from_camera);
  /// Re-evaluates the state at t_s with the prediction's largest position
  /// std. dev. (of the filter, once started).
  void update(double t_s, double position_sigma_m);
  /// The track is abandoned (its filter reset): lost if it ever tracked.
  void drop();

  TrackState state() const { return state_; }
  /// Whether a filter estimate exists that outputs may be published from.
  bool publishing() const { return state_ == TrackState::kTracking || state_ == TrackState::kCoasting; }
  /// Since the last accepted fix; infinity before the first.
  double time_since_fix(double t_s) const;
  /// Why the track is not tracking ("" when it is).
  const std::string& reason() const { return reason_; }

 private:
  TrackStateParams params_;
  TrackState state_ = TrackState::kSearching;
  bool has_fix_ = false;
  double last_fix_s_ = 0.0;
  double last_camera_fix_s_ = 0.0;
  int consecutive_ = 0;
  std::string reason_ = "no detection yet";
};

}  // namespace flisp::tracker

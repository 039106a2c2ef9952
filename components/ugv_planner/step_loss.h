// Stage 10 of the FLISP UGV planner: the step-loss safety stop. Fed once per frame with
// the path's reach along the tunnel, it decides when the view ahead keeps collapsing
// (blockage, silt, a dead end) or is too short to drive on, and the planner must report
// `stopped`. Not in the paper's equations; the experiments (section VI) name "step loss",
// the far end of the path lost to vibration (typically 2-3 m, paths of 47-48 m of 50).
//
// The prototype (shared/reference/flisp-parameters.md, row "step loss"): "when the
// farthest x shrinks by more than 0.1 m frame over frame it accumulates; after 45 such
// frames, if exp(accumulated - 40) > 10, planning stops". Read here as:
//  - "accumulated" is metres, the sum of the shrinks. Counted in frames it would be at
//    least 45 whenever the test runs, exp(45 - 40) = 148 > 10, and the exp test would
//    never decide anything. In metres the rule has two parts that both matter: a
//    sustained collapse (>= 45 shrinking frames, 4.5 s at 10 Hz) and a deep one:
//    exp(S - 40) > 10 <=> S > 40 + ln 10 = 42.30 m, i.e. a 50 m reach down to ~7.7 m.
//  - It is paid back when the reach grows again. The prototype says nothing; never
//    paying back would make the field's step-loss jitter (2-3 m down, then back up,
//    frame after frame) pass 42.3 m within a few seconds and stop a vehicle in a clear
//    tunnel. So S is a one-sided CUSUM with the prototype's dead band:
//        d_k = r_{k-1} - r_k  if |r_{k-1} - r_k| > shrink_threshold_m,  else 0
//        S_k = min(max(0, S_{k-1} + d_k),  r_start - r_k)
//    where r_start is the reach just before the episode's first counted shrink. The cap
//    keeps S from exceeding the reach's real drop (without it, small uncounted growths
//    between counted drops would let S climb while the reach stays put). An episode
//    ends, and the count of shrinking frames (d_k > 0) restarts, when S is back to 0.
//    Noise within +-shrink_threshold_m / 2 never counts (frame-over-frame changes stay
//    within the dead band).
//  - Stop ("reach_collapsed") when shrinking frames >= min_shrink_frames and
//    S > collapse_threshold_m.
// Also, not in the prototype: a single frame whose reach is under min_reach_m stops at
// once ("reach_too_short"): facing a wall at the start of a run the collapse rule would
// need 45 frames, and a slow approach (0.1 m per frame or less: up to 1 m/s at 10 Hz)
// never counts as shrinking at all. Default 5 m: a level OS1-64 1.2 m up first sees the floor
// about 4 m ahead (1.2 m / tan 16.6 deg), so a shorter path ends before any floor it
// could have been checked against.
//
// Recovery: a stop holds until the reach is at least resume_reach_m in resume_frames
// consecutive frames (default 20 m for 10 frames, 1 s): well above where either rule
// fires, so a blockage at 8-10 m seen through jitter does not make the vehicle creep
// on and off. Then S, the count and the stop are cleared. reset() starts a new run.
//
// The reach must be where the path's evidence ends (the farthest measured station, or
// where a blocked segment cuts it), not an extrapolation to the horizon: a path that
// always reaches path_horizon_m never collapses. path_reach_m() gives the farthest x of
// a path in the aligned frame. A non-finite or negative reach is taken as 0 m (stops).
//
// Deterministic; update() is O(1) with no allocation (reason() builds its string on
// demand).
// @see shared/reference/flisp-parameters.md ("step loss"); docs/ugv_planner.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flisp::ugv {

struct StepLossParams {
  /// A frame-over-frame change of the reach counts only when larger than this
  /// (prototype 0.1 m).
  double shrink_threshold_m = 0.1;
  /// Fewest shrinking frames in an episode before the collapse can stop (prototype 45).
  std::size_t min_shrink_frames = 45;
  /// The collapse S that stops (exclusive): the prototype's exp(S - 40) > 10,
  /// i.e. 40 + ln 10 m.
  double collapse_threshold_m = 42.30258509299405;
  /// A reach under this stops at once; 0 disables the rule.
  double min_reach_m = 5.0;
  /// A stop clears after resume_frames consecutive frames reaching at least this.
  double resume_reach_m = 20.0;
  std::size_t resume_frames = 10;

  /// "" when usable, else the first problem naming the field, its value and the allowed
  /// range, e.g. "step_loss.min_reach_m = -1 is outside [0, 1000] m". NaN never passes;
  /// resume_reach_m must be at least min_reach_m.
  std::string validate() const;
};

enum class StepLossCause {
  none,             ///< not stopped
  reach_collapsed,  ///< the prototype's rule: a sustained, deep collapse of the reach
  reach_too_short   ///< one frame's reach under min_reach_m
};
const char* to_string(StepLossCause cause);

/// The monitor's state after a frame.
struct StepLossStatus {
  bool stopped = false;
  StepLossCause cause = StepLossCause::none;
  std::size_t frames = 0;      ///< frames since construction or reset()
  double reach_m = 0.0;        ///< this frame's reach as used (0 for an invalid input)
  bool reach_invalid = false;  ///< this frame's input was NaN, infinite or negative
  /// The current collapse episode (frozen while stopped: they describe the stop).
  double collapse_m = 0.0;             ///< S
  std::size_t shrink_frames = 0;       ///< frames of the episode with a counted shrink
  double episode_start_reach_m = 0.0;  ///< r_start; the current reach when S = 0
  double stop_reach_m = 0.0;           ///< the reach in the frame that stopped
  std::size_t clear_frames = 0;        ///< consecutive frames >= resume_reach_m while stopped
};

/// The path's reach along the tunnel: the largest x of the finite points of a path in
/// the aligned frame (x along the tunnel at the vehicle); 0 when there is none.
double path_reach_m(const std::vector<Eigen::Vector3d>& path_aligned_m);

/// Stage 10. One per vehicle run; not thread-safe.
/// @code
///   StepLossMonitor step_loss(params.step_loss);  // once, at start-up
///   ...
///   if (step_loss.update(path_reach_m(path_aligned)).stopped)
///     return finish(PlanStatus::stopped, step_loss.reason());
/// @endcode
class StepLossMonitor {
 public:
  /// Throws std::invalid_argument with the validate() message for invalid params (at
  /// start-up; update() never throws).
  explicit StepLossMonitor(const StepLossParams& params = {});

  /// Feeds one frame's reach (metres) and returns the state after it.
  const StepLossStatus& update(double reach_m);

  const StepLossStatus& status() const { return status_; }
  bool stopped() const { return status_.stopped; }

  /// "" when not stopped, else why, naming the reach and the limits, and what clears it.
  std::string reason() const;

  /// Forgets everything: a new run.
  void reset();

 private:
  void stop(StepLossCause cause);

  StepLossParams params_;
  StepLossStatus status_;
  bool has_previous_ = false;
  double previous_reach_m_ = 0.0;
};

}  // namespace flisp::ugv

#include "components/ugv_planner/step_loss.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr std::size_t kMaxFrames = 1000000;

}  // namespace

std::string StepLossParams::validate() const {
  ParamCheck check("step_loss");
  check.range("shrink_threshold_m", shrink_threshold_m, 0.0, 100.0, "m");
  check.count("min_shrink_frames", min_shrink_frames, 1, kMaxFrames);
  check.range("collapse_threshold_m", collapse_threshold_m, 0.0, 1000.0, "m");
  check.range("min_reach_m", min_reach_m, 0.0, 1000.0, "m");
  check.interval(resume_reach_m >= min_reach_m && resume_reach_m <= 1000.0, "resume_reach_m",
                 resume_reach_m, "[min_reach_m = " + ParamCheck::number(min_reach_m) + ", 1000]",
                 "m");
  check.count("resume_frames", resume_frames, 1, kMaxFrames);
  return check.message();
}

const char* to_string(StepLossCause cause) {
  switch (cause) {
    case StepLossCause::none:
      return "none";
    case StepLossCause::reach_collapsed:
      return "reach_collapsed";
    case StepLossCause::reach_too_short:
      return "reach_too_short";
  }
  return "unknown";
}

double path_reach_m(const std::vector<Eigen::Vector3d>& path_aligned_m) {
  double reach = 0.0;
  for (const Eigen::Vector3d& p : path_aligned_m) {
    if (p.allFinite()) reach = std::max(reach, p.x());
  }
  return reach;
}

StepLossMonitor::StepLossMonitor(const StepLossParams& params) : params_(params) {
  if (std::string bad = params_.validate(); !bad.empty()) throw std::invalid_argument(bad);
}

void StepLossMonitor::reset() {
  status_ = StepLossStatus{};
  has_previous_ = false;
  previous_reach_m_ = 0.0;
}

void StepLossMonitor::stop(StepLossCause cause) {
  status_.stopped = true;
  status_.cause = cause;
  status_.stop_reach_m = status_.reach_m;
  status_.clear_frames = 0;
}

const StepLossStatus& StepLossMonitor::update(double reach_m) {
  StepLossStatus& s = status_;
  s.reach_invalid = !(std::isfinite(reach_m) && reach_m >= 0.0);
  const double r = s.reach_invalid ? 0.0 : reach_m;
  s.reach_m = r;
  ++s.frames;
  const bool first = !has_previous_;
  const double previous = previous_reach_m_;
  has_previous_ = true;
  previous_reach_m_ = r;

  if (s.stopped) {
    s.clear_frames = r >= params_.resume_reach_m ? s.clear_frames + 1 : 0;
    if (s.clear_frames >= params_.resume_frames) {
      s.stopped = false;
      s.cause = StepLossCause::none;
      s.clear_frames = 0;
      s.collapse_m = 0.0;
      s.shrink_frames = 0;
      s.episode_start_reach_m = r;
    }
    return s;
  }

  if (first) {
    s.episode_start_reach_m = r;
  } else {
    const double change = previous - r;  // > 0: the reach shrank
    const double counted = std::abs(change) > params_.shrink_threshold_m ? change : 0.0;
    if (counted > 0.0) ++s.shrink_frames;
    // One-sided CUSUM, never more than the reach's real drop in this episode.
    s.collapse_m = std::min(std::max(0.0, s.collapse_m + counted), s.episode_start_reach_m - r);
    if (s.collapse_m <= 0.0) {  // no episode (or it ended): restart from here
      s.collapse_m = 0.0;
      s.shrink_frames = 0;
      s.episode_start_reach_m = r;
    }
  }

  if (r < params_.min_reach_m) {
    stop(StepLossCause::reach_too_short);
  } else if (s.shrink_frames >= params_.min_shrink_frames &&
             s.collapse_m > params_.collapse_threshold_m) {
    stop(StepLossCause::reach_collapsed);
  }
  return s;
}

std::string StepLossMonitor::reason() const {
  const StepLossStatus& s = status_;
  if (!s.stopped) return "";
  std::ostringstream out;
  if (s.cause == StepLossCause::reach_too_short) {
    out << "the path reaches only " << s.stop_reach_m
        << " m ahead, under min_reach_m = " << params_.min_reach_m << " m";
  } else {
    out << "step loss: the path's reach collapsed from " << s.episode_start_reach_m << " m to "
        << s.stop_reach_m << " m, by " << s.collapse_m << " m over " << s.shrink_frames
        << " frames shrinking by more than " << params_.shrink_threshold_m
        << " m (limits: " << params_.min_shrink_frames << " frames and "
        << params_.collapse_threshold_m << " m)";
  }
  out << "; resumes after " << params_.resume_frames << " consecutive frames reaching at least "
      << params_.resume_reach_m << " m (" << s.clear_frames << " so far, now " << s.reach_m << " m";
  if (s.reach_invalid) out << ", the reach given was not a finite distance >= 0, taken as 0 m";
  out << ")";
  return out.str();
}

}  // namespace flisp::ugv

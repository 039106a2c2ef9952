#include "components/mission_monitor/mission_end.h"

#include <cmath>

#include "components/mission_monitor/number_text.h"

namespace flisp::mission {

const char* to_string(EndReason reason) {
  switch (reason) {
    case EndReason::kReachedEnd:
      return "reached_end";
    case EndReason::kMaxDuration:
      return "max_duration";
    case EndReason::kStalled:
      return "stalled";
    case EndReason::kInterrupted:
      return "interrupted";
  }
  return "?";
}

int travel_direction(double start_heading_rad) { return std::cos(start_heading_rad) >= 0.0 ? 1 : -1; }

MissionEnd::MissionEnd(const EndRule& rule, double world_length_m, int direction)
    : rule_(rule),
      world_length_m_(world_length_m),
      direction_(direction >= 0 ? 1 : -1),
      end_station_m_(direction_ > 0 ? world_length_m - rule.margin_m : rule.margin_m) {}

void MissionEnd::start(double t_s) {
  started_ = true;
  start_s_ = t_s;
  progress_ref_s_ = t_s;
}

void MissionEnd::progress(double t_s, double station_m) {
  if (!any_progress_) {
    progress_ref_station_m_ = station_m;  // the stall clock runs from the start
  } else if (along_m(progress_ref_station_m_, station_m) >= rule_.stall_distance_m) {
    progress_ref_s_ = t_s;
    progress_ref_station_m_ = station_m;
  }
  any_progress_ = true;
  station_m_ = station_m;
}

std::optional<MissionOutcome> MissionEnd::check(double t_s) const {
  if (!started_) return std::nullopt;
  const double elapsed_s = t_s - start_s_;
  if (any_progress_ && along_m(end_station_m_, station_m_) >= 0.0) {
    const double end_m = direction_ > 0 ? world_length_m_ : 0.0;
    return MissionOutcome{EndReason::kReachedEnd, kExitReachedEnd,
                          "the UGV reached station " + fixed(station_m_, 1) + " m (the end, " +
                              fixed(end_m, 1) + " m, less the " +
                              fixed(rule_.margin_m, 1) + " m margin) after " +
                              fixed(elapsed_s, 1) + " s"};
  }
  if (t_s - progress_ref_s_ >= rule_.stall_timeout_s) {
    const std::string where =
        any_progress_ ? "at station " + fixed(station_m_, 1) + " m" : "no progress report arrived";
    return MissionOutcome{EndReason::kStalled, kExitStalled,
                          "the UGV made no progress (" + fixed(rule_.stall_distance_m, 1) +
                              " m) for " + fixed(t_s - progress_ref_s_, 1) + " s, " + where};
  }
  if (rule_.max_duration_s > 0.0 && elapsed_s >= rule_.max_duration_s) {
    const std::string where = any_progress_ ? "the UGV at station " + fixed(station_m_, 1) +
                                                  " m of " + fixed(end_station_m_, 1) + " m"
                                            : "no progress report arrived";
    return MissionOutcome{EndReason::kMaxDuration, kExitMaxDuration,
                          "the mission ran for its maximum of " + fixed(rule_.max_duration_s, 1) +
                              " s of simulated time, " + where};
  }
  return std::nullopt;
}

}  // namespace flisp::mission

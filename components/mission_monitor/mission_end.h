// When a simulated mission is over, and with which exit status: the UGV
// reached the end of the tunnel (0), the mission ran out of simulated time
// (81), or the UGV made no progress for too long (82). The statuses are the
// process's (Component::request_shutdown; 80..99 are failures to flisp launch).
#pragma once

#include <optional>
#include <string>

namespace flisp::mission {

struct EndRule {
  /// The end is reached this far before the world's end: the UGV planner stops
  /// when its view of the tunnel ends, about 8 m before it.
  double margin_m = 10.0;
  double max_duration_s = 0.0;    ///< of simulated time since the start; 0: no limit
  double stall_timeout_s = 60.0;  ///< stalled after this long without progress
  double stall_distance_m = 0.5;  ///< what counts as progress along the tunnel
};

enum class EndReason { kReachedEnd, kMaxDuration, kStalled, kInterrupted };
/// "reached_end", "max_duration", "stalled", "interrupted" (stopped from outside).
const char* to_string(EndReason reason);

constexpr int kExitReachedEnd = 0;
constexpr int kExitMaxDuration = 81;
constexpr int kExitStalled = 82;

struct MissionOutcome {
  EndReason reason = EndReason::kInterrupted;
  int exit_status = 0;  ///< meaningless for kInterrupted: the process was stopped
  std::string text;     ///< one sentence with the numbers
};

/// +1 when the UGV travels towards the world's end (stations increasing), -1
/// towards station 0: the direction the world's ugv_start faces.
int travel_direction(double start_heading_rad);

class MissionEnd {
 public:
  /// `world_length_m`: the tunnel's centreline length; `direction`: +1 the end
  /// is the world's end, -1 it is station 0 (travel_direction()).
  MissionEnd(const EndRule& rule, double world_length_m, int direction = 1);

  /// The mission's start, simulated time [s]: durations count from here.
  void start(double t_s);
  /// The UGV's station [m] at t [s].
  void progress(double t_s, double station_m);
  /// The outcome when the mission is over at t [s], else nothing. Reaching the
  /// end wins over a stall, a stall over the time limit.
  std::optional<MissionOutcome> check(double t_s) const;

  double end_station_m() const { return end_station_m_; }
  int direction() const { return direction_; }
  /// Distance travelled towards the end from station `from_m` to station `to_m`.
  double along_m(double from_m, double to_m) const { return direction_ * (to_m - from_m); }
  bool started() const { return started_; }
  double start_s() const { return start_s_; }

 private:
  EndRule rule_;
  double world_length_m_;
  int direction_;
  double end_station_m_;
  bool started_ = false;
  double start_s_ = 0.0;
  bool any_progress_ = false;
  double station_m_ = 0.0;
  double progress_ref_s_ = 0.0;        // when the UGV last made progress
  double progress_ref_station_m_ = 0.0;  // where it was then
};

}  // namespace flisp::mission

#include "components/mission_monitor/progress_line.h"

#include <algorithm>
#include <cmath>

#include "components/mission_monitor/number_text.h"

namespace flisp::mission {

namespace {

constexpr std::size_t kBarWidth = 20;
constexpr std::size_t kReasonChars = 50;

std::string bar(double fraction) {
  const double clamped = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const auto full = static_cast<std::size_t>(std::lround(clamped * kBarWidth));
  return "[" + std::string(full, '#') + std::string(kBarWidth - full, '.') + "]";
}

std::string short_reason(const std::string& reason) {
  return reason.size() <= kReasonChars ? reason : reason.substr(0, kReasonChars - 3) + "...";
}

// Whole milliseconds, with a tenth below 10 ms (a 0.6 ms planner is not "1 ms").
std::string milliseconds(double seconds) {
  if (!std::isfinite(seconds)) return "-";
  return fixed(seconds * 1e3, seconds < 0.01 ? 1 : 0) + " ms";
}

std::vector<std::string> warnings(const MissionRecord& record) {
  std::vector<std::string> out;
  for (const Vehicle v : {Vehicle::kUgv, Vehicle::kUav}) {
    const PlannerCycles& planner = record.planner(v);
    if (planner.any() && planner.last_state() != CycleState::kOk) {
      out.push_back(std::string(to_string(v)) + " planner " + to_string(planner.last_state()) +
                    ": " + short_reason(planner.last_reason()));
    }
    if (record.holds(v).holding()) {
      // The planner's warning already says why when it is not OK.
      const bool explained = planner.any() && planner.last_state() != CycleState::kOk;
      out.push_back(std::string(to_string(v)) +
                    (explained ? " holds" : " hold: " + short_reason(record.holds(v).reason())));
    }
  }
  if (record.uav_outside_comm()) out.push_back("uav outside the communication sphere");
  const CollisionLog& collisions = record.collisions();
  if (collisions.count() > 0) {
    const CollisionEvent& last = collisions.last();
    out.push_back(std::to_string(collisions.count()) +
                  (collisions.count() == 1 ? " collision" : " collisions") + " (last: " +
                  to_string(last.vehicle) + " " + last.obstacle + " at " + fixed(last.t_s, 1) +
                  " s)");
  }
  return out;
}

}  // namespace

ProgressView progress_view(MissionRecord& record, const MissionEnd& end, double sim_s,
                           double wall_s) {
  ProgressView view;
  view.covered_m = end.along_m(record.first_station_m(), record.station_m());
  view.total_m = end.along_m(record.first_station_m(), end.end_station_m());
  view.sim_s = sim_s;
  view.wall_s = wall_s;
  view.ugv_latency_s = record.planner(Vehicle::kUgv).take_window_median_s();
  view.uav_latency_s = record.planner(Vehicle::kUav).take_window_median_s();
  view.separation_m = record.current_separation_m();
  view.warnings = warnings(record);
  return view;
}

std::string progress_line(const ProgressView& view, std::size_t width) {
  const double fraction = view.covered_m / view.total_m;
  std::string line = bar(fraction) + " " + fixed(view.covered_m, 1) + "/" +
                     fixed(view.total_m, 1) + " m " +
                     (std::isfinite(fraction) ? fixed(100.0 * fraction, 0) + "%" : "-") +
                     "  sim " + fixed(view.sim_s, 1) + " s  wall " + fixed(view.wall_s, 1) +
                     " s  pace " + fixed(view.sim_s / view.wall_s, 2) + "x  ugv " +
                     milliseconds(view.ugv_latency_s) + "  uav " +
                     milliseconds(view.uav_latency_s) + "  sep " + fixed(view.separation_m, 1) +
                     " m";
  for (std::size_t i = 0; i < view.warnings.size(); ++i) {
    line += (i == 0 ? "  | " : "; ") + view.warnings[i];
  }
  if (width > 0 && line.size() > width) line.resize(width);
  return line;
}

}  // namespace flisp::mission

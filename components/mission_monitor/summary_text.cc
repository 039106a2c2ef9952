#include "components/mission_monitor/summary_text.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "components/mission_monitor/number_text.h"

namespace flisp::mission {

namespace {

constexpr std::size_t kBusiestListed = 5;

std::string ms(double seconds) { return fixed(seconds * 1e3, seconds < 0.01 ? 1 : 0) + " ms"; }

std::string line(const std::string& topic, const std::string& text) {
  std::string padded = "  " + topic;
  padded.resize(std::max<std::size_t>(padded.size() + 1, 14), ' ');
  return padded + text + "\n";
}

std::string planner_text(const PlannerCycles& p) {
  const Percentiles latency = p.latency();
  std::string text = std::to_string(p.cycles()) + " cycles, " +
                     fixed(100.0 * p.success_rate(), 1) + " % OK or DEGRADED; latency median " +
                     ms(latency.median) + ", p99 " + ms(latency.p99);
  std::string failures;
  for (std::size_t i = 0; i < kCycleStates; ++i) {
    const auto state = static_cast<CycleState>(i);
    if (is_success(state) || p.count(state) == 0) continue;
    failures += (failures.empty() ? "" : ", ") + std::to_string(p.count(state)) + " " +
                to_string(state);
  }
  return failures.empty() ? text : text + " (" + failures + ")";
}

std::string per_vehicle(const MissionRecord& record,
                        std::string (*describe)(const MissionRecord&, Vehicle)) {
  return "ugv " + describe(record, Vehicle::kUgv) + " | uav " + describe(record, Vehicle::kUav);
}

std::string track_text(const MissionRecord& r, Vehicle v) {
  const DrivenTrack& t = r.track(v);
  return "S " + fixed(t.smoothness_rad(), 2) + " rad, tau " + fixed(t.tortuosity(), 3) + " over " +
         fixed(t.length_m(), 1) + " m";
}

std::string planned_text(const MissionRecord& r, Vehicle v) {
  const PlannedPaths& p = r.planned_paths(v);
  return "S mean " + fixed(p.smoothness_rad().mean(), 2) + " rad, tau mean " +
         fixed(p.tortuosity().mean(), 3) + " (" + std::to_string(p.paths()) + " paths, " +
         std::to_string(p.empty_paths()) + " empty)";
}

std::string clearance_text(const MissionRecord& r, Vehicle v) {
  const VehicleClearance& c = r.clearance(v);
  return "wall " + fixed(c.wall.distance_m, 2) + ", gate " + fixed(c.gate.distance_m, 2) +
         ", person " + fixed(c.person.distance_m, 2) + " m";
}

std::string holds_text(const MissionRecord& r, Vehicle v) {
  const HoldRecord& h = r.holds(v);
  std::string text = std::to_string(h.episodes()) + " (" + fixed(h.hold_time_s(), 1) + " s)";
  if (!h.first_episodes().empty()) text += ", first: " + h.first_episodes().front().reason;
  return text;
}

std::string cpu_text(const CpuShares& cpu) {
  std::vector<std::pair<double, std::string>> busiest;
  for (const auto& [name, share] : cpu.components()) busiest.emplace_back(share.mean(), name);
  std::sort(busiest.rbegin(), busiest.rend());
  std::string text = fixed(cpu.total_mean(), 2) + " cores in all";
  for (std::size_t i = 0; i < busiest.size() && i < kBusiestListed; ++i) {
    text += (i == 0 ? "; busiest " : ", ") + busiest[i].second + " " + fixed(busiest[i].first, 2);
  }
  return text;
}

}  // namespace

std::string summary_text(const MissionRecord& record, const MissionFacts& facts) {
  const double covered = facts.direction * (record.station_m() - record.first_station_m());
  const double total = facts.direction * (facts.end_station_m - record.first_station_m());
  const double pace = facts.sim_s / facts.wall_s;
  const RecordParams& params = record.params();
  const RunningStats& sep = record.separation();
  const RunningStats& cruise = record.cruise().stats();
  const CollisionLog& collisions = record.collisions();

  std::string text = "mission summary, world '" + facts.world_name + "': " +
                     to_string(facts.outcome.reason) + ": " + facts.outcome.text + "\n";
  text += line("distance", fixed(covered, 1) + " of " + fixed(total, 1) + " m, station " +
                               fixed(record.first_station_m(), 1) + " to " +
                               fixed(record.station_m(), 1) + " m");
  text += line("duration", "sim " + fixed(facts.sim_s, 1) + " s, wall " + fixed(facts.wall_s, 1) +
                               " s, pace " + fixed(pace, 2) + "x (" +
                               (pace >= kKeptUpPace ? "kept up with" : "slower than") +
                               " real time)");
  text += line("ugv planner", planner_text(record.planner(Vehicle::kUgv)));
  text += line("uav planner", planner_text(record.planner(Vehicle::kUav)));
  text += line("driven", per_vehicle(record, track_text));
  text += line("planned", per_vehicle(record, planned_text));
  text += line("clearance", per_vehicle(record, clearance_text));
  text += line("comm", "UAV outside the " + fixed(params.comm_radius_m, 1) + " m sphere " +
                           fixed(record.comm_outside_s(), 1) + " s of " +
                           fixed(record.comm_observed_s(), 1) + " s, at most " +
                           fixed(record.comm_max_distance_m(), 2) + " m from its centre");
  text += line("separation", "min " + fixed(sep.min(), 2) + ", mean " + fixed(sep.mean(), 2) +
                                 ", max " + fixed(sep.max(), 2) + " m");
  text += line("holds", per_vehicle(record, holds_text));
  std::string collision_text = std::to_string(collisions.count());
  for (const CollisionEvent& event : collisions.first()) {
    collision_text += "; " + std::string(to_string(event.vehicle)) + " " + event.obstacle +
                      " at " + fixed(event.t_s, 2) + " s";
  }
  text += line("collisions", collision_text);
  text += line("tilt", "UGV at most " + fixed(record.ugv_tilt().max(), 3) + " rad from level");
  text += line("cruise", "UGV speed mean " + fixed(cruise.mean(), 3) + ", std " +
                             fixed(cruise.std(), 3) + ", min " + fixed(cruise.min(), 3) +
                             ", max " + fixed(cruise.max(), 3) + " m/s (" +
                             std::to_string(cruise.count()) + " samples)");
  text += line("cpu", cpu_text(record.cpu()));
  return text;
}

}  // namespace flisp::mission

#include "components/mission_monitor/summary_json.h"

#include <cstdint>
#include <limits>

#include "components/mission_monitor/number_text.h"

namespace flisp::mission {

namespace {

constexpr Vehicle kVehicles[] = {Vehicle::kUgv, Vehicle::kUav};
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();  // rendered null

Json count(std::size_t n) { return Json::count(static_cast<std::uint64_t>(n)); }

Json moments(const RunningStats& stats) {
  return Json::object()
      .set("samples", count(stats.count()))
      .set("mean", Json::number(stats.mean()))
      .set("std", Json::number(stats.std()))
      .set("min", Json::number(stats.min()))
      .set("max", Json::number(stats.max()));
}

Json planner_json(const PlannerCycles& planner) {
  Json states = Json::object();
  for (std::size_t i = 0; i < kCycleStates; ++i) {
    const auto state = static_cast<CycleState>(i);
    states.set(to_string(state), count(planner.count(state)));
  }
  const Percentiles latency = planner.latency();
  return Json::object()
      .set("cycles", count(planner.cycles()))
      .set("successes", count(planner.successes()))
      .set("success_rate", Json::number(planner.success_rate()))
      .set("states", std::move(states))
      .set("latency_s", Json::object()
                            .set("samples", count(latency.count))
                            .set("median", Json::number(latency.median))
                            .set("p99", Json::number(latency.p99))
                            .set("max", Json::number(latency.max)));
}

Json track_json(const DrivenTrack& track) {
  return Json::object()
      .set("points", count(track.points().size()))
      .set("length_m", Json::number(track.length_m()))
      .set("smoothness_rad", Json::number(track.smoothness_rad()))
      .set("tortuosity", Json::number(track.tortuosity()));
}

Json planned_json(const PlannedPaths& paths) {
  auto mean_max = [](const RunningStats& s) {
    return Json::object().set("mean", Json::number(s.mean())).set("max", Json::number(s.max()));
  };
  return Json::object()
      .set("paths", count(paths.paths()))
      .set("empty", count(paths.empty_paths()))
      .set("smoothness_rad", mean_max(paths.smoothness_rad()))
      .set("tortuosity", mean_max(paths.tortuosity()));
}

Json approach_json(const ClosestApproach& approach) {
  return Json::object()
      .set("min_m", Json::number(approach.distance_m))
      .set("t_s", Json::number(approach.t_s))
      .set("station_m", Json::number(approach.station_m));
}

Json holds_json(const HoldRecord& holds) {
  Json first = Json::array();
  for (const HoldEpisode& episode : holds.first_episodes()) {
    first.push(Json::object()
                   .set("start_s", Json::number(episode.start_s))
                   .set("duration_s", Json::number(episode.duration_s))
                   .set("reason", Json::text(episode.reason)));
  }
  return Json::object()
      .set("episodes", count(holds.episodes()))
      .set("time_s", Json::number(holds.hold_time_s()))
      .set("first", std::move(first));
}

Json collisions_json(const CollisionLog& log) {
  Json first = Json::array();
  for (const CollisionEvent& event : log.first()) {
    first.push(Json::object()
                   .set("t_s", Json::number(event.t_s))
                   .set("vehicle", Json::text(to_string(event.vehicle)))
                   .set("obstacle", Json::text(event.obstacle))
                   .set("point_m", Json::array()
                                       .push(Json::number(event.point.x()))
                                       .push(Json::number(event.point.y()))
                                       .push(Json::number(event.point.z())))
                   .set("penetration_m", Json::number(event.penetration_m)));
  }
  return Json::object()
      .set("count", count(log.count()))
      .set("ugv", count(log.count(Vehicle::kUgv)))
      .set("uav", count(log.count(Vehicle::kUav)))
      .set("first", std::move(first));
}

Json cpu_json(const CpuShares& cpu) {
  Json components = Json::array();
  for (const auto& [name, share] : cpu.components()) {
    components.push(Json::object()
                        .set("name", Json::text(name))
                        .set("reports", count(share.count()))
                        .set("mean", Json::number(share.mean()))
                        .set("max", Json::number(share.max())));
  }
  return Json::object()
      .set("source", Json::text("flisp/health cpu_fraction: executor thread CPU per wall second, "
                                "1.0 = one core"))
      .set("total_mean", Json::number(cpu.total_mean()))
      .set("components", std::move(components));
}

}  // namespace

Json summary_json(const MissionRecord& record, const MissionFacts& facts) {
  const RecordParams& params = record.params();
  const double covered_m = facts.direction * (record.station_m() - record.first_station_m());
  const double total_m = facts.direction * (facts.end_station_m - record.first_station_m());
  const double pace = facts.sim_s / facts.wall_s;
  const bool interrupted = facts.outcome.reason == EndReason::kInterrupted;  // no status of ours

  Json planners = Json::object().set(
      "success_states", Json::array().push(Json::text("OK")).push(Json::text("DEGRADED")));
  Json tracks = Json::object()
                    .set("source", Json::text("ground truth, one point per spacing_m of travel"))
                    .set("spacing_m", Json::number(params.track_spacing_m));
  Json planned = Json::object().set(
      "source", Json::text("every path each planner published, each on its own; mean and max "
                           "over the paths with two or more points"));
  Json clearance = Json::object().set(
      "reference", Json::text("ugv: ugv_reference_height_m above base_link; uav: its centre. "
                              "Distances from that point, not from the body's surface"));
  clearance.set("ugv_reference_height_m", Json::number(params.ugv_reference_height_m));
  Json holds = Json::object();
  for (const Vehicle v : kVehicles) {
    planners.set(to_string(v), planner_json(record.planner(v)));
    tracks.set(to_string(v), track_json(record.track(v)));
    planned.set(to_string(v), planned_json(record.planned_paths(v)));
    const VehicleClearance& c = record.clearance(v);
    clearance.set(to_string(v), Json::object()
                                    .set("wall", approach_json(c.wall))
                                    .set("gate", approach_json(c.gate))
                                    .set("person", approach_json(c.person)));
    holds.set(to_string(v), holds_json(record.holds(v)));
  }

  const RunningStats& separation = record.separation();
  const RunningStats& cruise = record.cruise().stats();
  return Json::object()
      .set("world", Json::object()
                        .set("name", Json::text(facts.world_name))
                        .set("file", Json::text(facts.world_file))
                        .set("length_m", Json::number(facts.world_length_m))
                        .set("end_station_m", Json::number(facts.end_station_m)))
      .set("outcome", Json::object()
                          .set("reason", Json::text(to_string(facts.outcome.reason)))
                          .set("text", Json::text(facts.outcome.text))
                          .set("exit_status", interrupted ? Json::number(kNoValue)
                                                          : Json::count(static_cast<std::uint64_t>(
                                                                facts.outcome.exit_status))))
      .set("distance", Json::object()
                           .set("start_station_m", Json::number(record.first_station_m()))
                           .set("final_station_m", Json::number(record.station_m()))
                           .set("covered_m", Json::number(covered_m))
                           .set("total_m", Json::number(total_m))
                           .set("fraction", Json::number(covered_m / total_m)))
      .set("duration", Json::object()
                           .set("sim_s", Json::number(facts.sim_s))
                           .set("wall_s", Json::number(facts.wall_s))
                           .set("pace", Json::number(pace)))
      .set("real_time", Json::object()
                            .set("pace", Json::number(pace))
                            .set("kept_up", Json::boolean(pace >= kKeptUpPace))
                            .set("rule", Json::text("kept up when sim_s / wall_s >= " +
                                                    fixed(kKeptUpPace, 2))))
      .set("planners", std::move(planners))
      .set("path_quality",
           Json::object()
               .set("definition",
                    Json::text("paper VI-A: smoothness S = sum of the angles between consecutive "
                               "segments [rad]; tortuosity = path length / distance between its "
                               "ends"))
               .set("driven_tracks", std::move(tracks))
               .set("planned_paths", std::move(planned)))
      .set("clearance", std::move(clearance))
      .set("communication",
           Json::object()
               .set("centre", Json::text("comm_height_m above the UGV (P_lowest, eq. 25)"))
               .set("radius_m", Json::number(params.comm_radius_m))
               .set("height_m", Json::number(params.comm_height_m))
               .set("observed_s", Json::number(record.comm_observed_s()))
               .set("outside_s", Json::number(record.comm_outside_s()))
               .set("outside_fraction",
                    Json::number(record.comm_outside_s() / record.comm_observed_s()))
               .set("max_distance_m", Json::number(record.comm_max_distance_m())))
      .set("separation_m", Json::object()
                               .set("min", Json::number(separation.min()))
                               .set("mean", Json::number(separation.mean()))
                               .set("max", Json::number(separation.max())))
      .set("holds", std::move(holds))
      .set("collisions", collisions_json(record.collisions()))
      .set("ugv_cruise_speed_mps",
           moments(cruise)
               .set("settle_s", Json::number(record.cruise().settle_s()))
               .set("rule", Json::text("ground-truth speed once the UGV follower has commanded "
                                       "motion (no hold) for settle_s")))
      .set("ugv_tilt_rad",
           moments(record.ugv_tilt())
               .set("rule", Json::text("angle between the UGV's up axis and the vertical, "
                                       "ground truth")))
      .set("cpu", cpu_json(record.cpu()));
}

}  // namespace flisp::mission

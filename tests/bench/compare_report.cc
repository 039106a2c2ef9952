#include "tests/bench/compare_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace flisp::bench {

namespace {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

std::string statuses_text(const std::map<std::string, std::size_t>& statuses) {
  std::string text;
  for (const auto& [status, count] : statuses) text += (text.empty() ? "" : ", ") + status + " " + std::to_string(count);
  return text;
}

std::string ratio_text(double ratio) { return ratio > 0.0 ? fixed(ratio, ratio < 100 ? 1 : 0) + "×" : "n/a"; }

// The time column: mean (median).
std::string time_text(const Stats& s) { return fixed(s.mean, 3) + " (" + fixed(s.median, 3) + ")"; }

struct Goal {
  std::string what, measured;
  bool pass;
};

std::vector<Goal> goals(const CompareSummary& summary) {
  const auto& t1 = summary.table1_all;
  const auto& t3 = summary.tunnel;
  // CPU time: see cpu_speedup(); the wall-clock ratios are printed beside them.
  const double t1_astar = cpu_speedup(t1[kFlisp], t1[kAstar]), t1_rrt = cpu_speedup(t1[kFlisp], t1[kRrtStar]);
  const double t3_astar = cpu_speedup(t3[kFlisp], t3[kAstar]), t3_rrt = cpu_speedup(t3[kFlisp], t3[kRrtStar]);
  return {
      {"FLISP >= 50x faster than grid A* (Table I frames, median CPU time)", ratio_text(t1_astar), t1_astar >= kGoalSpeedupAstar},
      {"FLISP >= 50x faster than grid A* (tunnel frames, median CPU time)", ratio_text(t3_astar), t3_astar >= kGoalSpeedupAstar},
      {"FLISP >= 10000x faster than Informed RRT* (Table I frames, median CPU time)", ratio_text(t1_rrt), t1_rrt >= kGoalSpeedupRrt},
      {"FLISP >= 10000x faster than Informed RRT* (tunnel frames, median CPU time)", ratio_text(t3_rrt), t3_rrt >= kGoalSpeedupRrt},
      {"FLISP S <= 0.016 rad (tunnel, mean per plan)", fixed(t3[kFlisp].smoothness_rad.mean, 4) + " rad",
       t3[kFlisp].smoothness_rad.mean <= kGoalSmoothnessRad},
      {"FLISP tau <= 1.03 (tunnel, mean per plan)", fixed(t3[kFlisp].tortuosity.mean, 4),
       t3[kFlisp].tortuosity.mean <= kGoalTortuosity},
      {"FLISP success 100 % (tunnel frames)", fixed(t3[kFlisp].success_percent(), 1) + " %",
       t3[kFlisp].success_percent() >= kGoalSuccessPercent},
      {"FLISP success 100 % (Table I frames)", fixed(t1[kFlisp].success_percent(), 1) + " %",
       t1[kFlisp].success_percent() >= kGoalSuccessPercent},
  };
}

struct Failure {
  std::string where;  // "scenario 7 (curve_several_people)", "tunnel trial 2"
  int planner;
  const FrameResult* frame;
  const PlannerSample* sample;
};

constexpr int kFailureRows = 30;

// Every frame a planner did not pass: no path, or one closer than the UGV's half width.
std::vector<Failure> failures(const CompareResults& results) {
  std::vector<Failure> out;
  const auto add = [&](const std::string& where, const FrameResult& frame) {
    for (int p = 0; p < kPlannerCount; ++p) {
      const PlannerSample& s = frame.planners[static_cast<std::size_t>(p)];
      if (!s.success()) out.push_back({where, p, &frame, &s});
    }
  };
  for (const ScenarioResult& scenario : results.scenarios) {
    for (const FrameResult& frame : scenario.frames) {
      add("scenario " + std::to_string(scenario.scenario->number) + " (" + frame.world + ")", frame);
    }
  }
  for (std::size_t i = 0; i < results.tunnel.frames.size(); ++i) {
    add("tunnel trial " + std::to_string(results.tunnel.trial_of_frame[i] + 1), results.tunnel.frames[i]);
  }
  return out;
}

const char* kLocalization =
    "ground truth: each frame is simulated from the vehicle's true pose and every planner plans in "
    "that frame's LiDAR frame, so SLAM drift (the paper's LIO-SAM and Fast-LIO2 failures) is not "
    "part of the comparison";

const char* kTunnelMethod =
    "open loop: frames every spacing metres along the true path (lateral offset up to 0.2 m, yaw up "
    "to 0.03 rad), each planned by all three planners; success = a path whose every point keeps the "
    "UGV's 0.4 m half width from people, gates and the wall; S and tau per planned path";

}  // namespace

std::string markdown_report(const CompareResults& results, const CompareSummary& summary,
                            const std::string& command) {
  std::ostringstream md;
  const CompareOptions& o = results.options;
  std::size_t frames = results.tunnel.frames.size();
  for (const ScenarioResult& s : results.scenarios) frames += s.frames.size();
  md << "# flisp bench compare\n\n"
     << "- command: `" << command << "`\n"
     << "- " << results.started_utc << ", " << results.machine << ", load average " << results.load_average << "\n"
     << "- " << (o.quick ? "quick run (CI smoke), " : "") << o.table1_trials << " frames per scenario, "
     << o.tunnel_trials << " tunnel trials every " << fixed(o.tunnel_spacing_m, 1) << " m from "
     << fixed(results.tunnel.from_m, 0) << " to " << fixed(results.tunnel.to_m, 0) << " m; " << frames
     << " frames in " << fixed(results.elapsed_s, 1) << " s\n"
     << "- every frame: a simulated OS1-64 sweep (64 × 1024, seeded noise) planned on one thread by FLISP, "
     << "grid A*, Informed RRT* (budget " << fixed(o.rrt_budget_s, 1) << " s) and the UAV planner on FLISP's path\n"
     << "- localization: " << kLocalization << "\n\n";

  md << "## Table I: time per frame [ms], mean (median)\n\n"
     << "| # | scenario | frames | paper UGV | FLISP | grid A* | Informed RRT* | A*/FLISP | RRT*/FLISP | A*/FLISP CPU "
        "| RRT*/FLISP CPU | paper UAV | UAV |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    const CompareScenario& sc = *s.result->scenario;
    md << "| " << sc.number << " | " << sc.name << " | " << s.result->frames.size() << " | "
       << fixed(sc.paper.ugv_ms, 2) << " | " << time_text(s.planners[kFlisp].time_ms) << " | "
       << time_text(s.planners[kAstar].time_ms) << " | " << time_text(s.planners[kRrtStar].time_ms) << " | "
       << ratio_text(speedup(s.planners[kFlisp], s.planners[kAstar])) << " | "
       << ratio_text(speedup(s.planners[kFlisp], s.planners[kRrtStar])) << " | "
       << ratio_text(cpu_speedup(s.planners[kFlisp], s.planners[kAstar])) << " | "
       << ratio_text(cpu_speedup(s.planners[kFlisp], s.planners[kRrtStar])) << " | " << fixed(sc.paper.uav_ms, 2)
       << " | " << time_text(s.uav.time_ms) << " |\n";
  }
  const auto& all = summary.table1_all;
  md << "| all | | " << all[kFlisp].frames << " | | " << time_text(all[kFlisp].time_ms) << " | "
     << time_text(all[kAstar].time_ms) << " | " << time_text(all[kRrtStar].time_ms) << " | "
     << ratio_text(speedup(all[kFlisp], all[kAstar])) << " | " << ratio_text(speedup(all[kFlisp], all[kRrtStar]))
     << " | " << ratio_text(cpu_speedup(all[kFlisp], all[kAstar])) << " | "
     << ratio_text(cpu_speedup(all[kFlisp], all[kRrtStar]))
     << " | | |\n\nA*/FLISP and RRT*/FLISP: the baseline's median time over FLISP's on the same frames "
     << "(the speed-up); CPU: the same with the planning thread's CPU time, which a loaded machine does not "
     << "inflate (a 1 ms call mostly runs within one time slice, a 10-100 ms call is preempted). The paper's "
     << "times are from its i7-12700 simulation host.\n\n";

  md << "## Table I: waypoints and path length [m], means over the frames with a path\n\n"
     << "| # | paper UGV wp | FLISP wp | A* wp | RRT* wp | paper UAV wp | UAV wp | paper UGV m | FLISP m | A* m | RRT* m "
        "| paper UAV m | UAV m |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    const PaperTable1& p = s.result->scenario->paper;
    md << "| " << s.result->scenario->number << " | " << fixed(p.ugv_waypoints, 2) << " | "
       << fixed(s.planners[kFlisp].waypoints.mean, 2) << " | " << fixed(s.planners[kAstar].waypoints.mean, 2) << " | "
       << fixed(s.planners[kRrtStar].waypoints.mean, 2) << " | " << fixed(p.uav_waypoints, 2) << " | "
       << fixed(s.uav.waypoints.mean, 2) << " | " << fixed(p.ugv_length_m, 2) << " | "
       << fixed(s.planners[kFlisp].length_m.mean, 2) << " | " << fixed(s.planners[kAstar].length_m.mean, 2) << " | "
       << fixed(s.planners[kRrtStar].length_m.mean, 2) << " | " << fixed(p.uav_length_m, 2) << " | "
       << fixed(s.uav.length_m.mean, 2) << " |\n";
  }
  md << "\nHorizons: FLISP 50 m, A* 30 m, RRT* 25 m (Table II), so the baselines' paths are shorter by design.\n\n";

  md << "## Table I: path quality against the world's truth (not in the paper)\n\n"
     << "| # | planner | statuses | success | S mean [rad] | τ mean | lateral error mean / max [m] | min clearance, "
        "median / min [m] |\n|---|---|---|---|---|---|---|---|\n";
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    for (int p = 0; p < kPlannerCount; ++p) {
      const PlannerSummary& ps = s.planners[p];
      md << "| " << s.result->scenario->number << " | " << planner_label(p) << " | " << statuses_text(ps.statuses)
         << " | " << ps.success << "/" << ps.frames << " | " << fixed(ps.smoothness_rad.mean, 3) << " | "
         << fixed(ps.tortuosity.mean, 3) << " | " << fixed(ps.lateral_mean_m.mean, 2) << " / "
         << fixed(ps.lateral_max_m, 2) << " | " << fixed(ps.min_clearance_m.median, 2) << " / "
         << fixed(ps.min_clearance_m.min, 2) << (ps.tightest.empty() ? "" : " (" + ps.tightest + ")") << " |\n";
    }
  }
  md << "\nLateral error: offset of the path from the true centreline, sampled every 0.2 m along it (a person "
     << "in the way makes it large by design). Clearance: plan-view distance from the path to a person, a gate's "
     << "solid part or where the floor turns into wall; success: a path (ok or degraded) keeping at least the "
     << "UGV's 0.4 m half width.\n\n";

  md << "## Grid A* stages (the paper's Fig. 23), median ms\n\n| # | rasterization | inflation | search | total |\n"
     << "|---|---|---|---|---|\n";
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    const auto& st = s.planners[kAstar].stage_median_ms;
    const auto get = [&](const char* k) { const auto it = st.find(k); return it == st.end() ? NAN : it->second; };
    md << "| " << s.result->scenario->number << " | " << fixed(get("rasterization"), 2) << " | "
       << fixed(get("inflation"), 2) << " | " << fixed(get("search"), 2) << " | " << fixed(get("total"), 2) << " |\n";
  }

  const auto& t3 = summary.tunnel;
  md << "\n## Table III: the 1.2 km tunnel (`" << kTunnelWorld << "`)\n\n"
     << "Method: " << kTunnelMethod << ". " << results.tunnel.frames.size() << " frames in " << results.tunnel.trials
     << " trials.\n\n| metric | paper I (FLISP) | FLISP | paper III (A*) | grid A* | paper II (RRT*) | Informed RRT* |\n"
     << "|---|---|---|---|---|---|---|\n";
  const int order[] = {kFlisp, kAstar, kRrtStar};
  const auto row = [&](const std::string& name, auto paper, auto ours) {
    md << "| " << name;
    for (int p : order) md << " | " << paper(paper_table3(p)) << " | " << ours(t3[p], p);
    md << " |\n";
  };
  row("success [%]", [](const PaperTable3& p) { return fixed(p.success_percent, 1); },
      [](const PlannerSummary& s, int) { return fixed(s.success_percent(), 1); });
  row("trials without a failed frame", [](const PaperTable3&) { return std::string("-"); },
      [&](const PlannerSummary&, int p) {
        return std::to_string(summary.tunnel_clean_trials[p]) + "/" + std::to_string(results.tunnel.trials);
      });
  row("smoothness S [rad]", [](const PaperTable3& p) { return fixed(p.smoothness_rad, 3); },
      [](const PlannerSummary& s, int) { return fixed(s.smoothness_rad.mean, 3) + " ± " + fixed(s.smoothness_rad.stddev, 3); });
  row("tortuosity τ", [](const PaperTable3& p) { return fixed(p.tortuosity, 2); },
      [](const PlannerSummary& s, int) { return fixed(s.tortuosity.mean, 3); });
  row("latency [ms]", [](const PaperTable3& p) { return fixed(p.latency_ms, 2) + " ± " + fixed(p.latency_std_ms, 2); },
      [](const PlannerSummary& s, int) { return fixed(s.time_ms.mean, 3) + " ± " + fixed(s.time_ms.stddev, 3); });
  row("latency median / p99 [ms]", [](const PaperTable3&) { return std::string("-"); },
      [](const PlannerSummary& s, int) { return fixed(s.time_ms.median, 3) + " / " + fixed(s.time_ms.p99, 3); });
  row("CPU load [% of a core at 10 Hz]", [](const PaperTable3& p) { return fixed(p.cpu_percent, 2) + " ± " + fixed(p.cpu_std_percent, 2); },
      [](const PlannerSummary& s, int) { return fixed(s.cpu_load_percent, 2) + " ± " + fixed(s.cpu_load_std_percent, 2); });
  row("RAM [MB]: paper; ours: peak RSS rise in one call", [](const PaperTable3& p) { return fixed(p.ram_mb, 1); },
      [](const PlannerSummary& s, int) { return fixed(s.rss_rise_mib, 1) + " MiB"; });
  row("lateral error mean / max [m]", [](const PaperTable3&) { return std::string("-"); },
      [](const PlannerSummary& s, int) { return fixed(s.lateral_mean_m.mean, 2) + " / " + fixed(s.lateral_max_m, 2); });
  row("min clearance [m]", [](const PaperTable3&) { return std::string("-"); },
      [](const PlannerSummary& s, int) { return fixed(s.min_clearance_m.min, 2) + (s.tightest.empty() ? "" : " (" + s.tightest + ")"); });
  row("statuses", [](const PaperTable3&) { return std::string("-"); },
      [](const PlannerSummary& s, int) { return statuses_text(s.statuses); });
  md << "\nCPU load: CPU time per frame over the OS1's 100 ms frame period (the paper's is of its whole "
     << "machine, with SLAM). RAM: the paper's is its processes' (with SLAM and global maps); ours is how far "
     << "the process's peak RSS rose during one planner call above the RSS before it (malloc_trim, then Linux "
     << "clear_refs), the largest over the first " << results.tunnel.memory_probe_frames
     << " tunnel frames, each planned once more untimed for this; the whole process (simulator, all planners, "
     << "one frame) peaked at "
     << fixed(std::max({t3[kFlisp].peak_rss_mib, t3[kAstar].peak_rss_mib, t3[kRrtStar].peak_rss_mib}), 1)
     << " MiB.\n\n";

  md << "## Frames without success (the first " << kFailureRows << ")\n\n"
     << "| where | planner | station [m] | status | min clearance [m] | reason |\n|---|---|---|---|---|---|\n";
  int rows = 0;
  for (const Failure& f : failures(results)) {
    if (rows++ == kFailureRows) break;
    md << "| " << f.where << " | " << planner_label(f.planner) << " | " << fixed(f.frame->pose.station_m, 1) << " | "
       << f.sample->status << " | "
       << (f.sample->usable() ? fixed(f.sample->truth.min_clearance_m, 2) + " (" + f.sample->truth.nearest + ")" : "-")
       << " | " << f.sample->reason.substr(0, 160) << " |\n";
  }
  md << "\n";

  md << "## Ratios measured in this run (baseline median time / FLISP median time, wall clock and CPU)\n\n"
     << "| | Table I, all frames | Table III tunnel | paper (Table III) |\n|---|---|---|---|\n"
     << "| grid A* / FLISP | " << ratio_text(speedup(all[kFlisp], all[kAstar])) << " | "
     << ratio_text(speedup(t3[kFlisp], t3[kAstar])) << " | " << ratio_text(49.93 / 7.05) << " (means) |\n"
     << "| Informed RRT* / FLISP | " << ratio_text(speedup(all[kFlisp], all[kRrtStar])) << " | "
     << ratio_text(speedup(t3[kFlisp], t3[kRrtStar])) << " | " << ratio_text(6492.61 / 7.05) << " (means) |\n"
     << "| grid A* / FLISP, CPU time | " << ratio_text(cpu_speedup(all[kFlisp], all[kAstar])) << " | "
     << ratio_text(cpu_speedup(t3[kFlisp], t3[kAstar])) << " | |\n"
     << "| Informed RRT* / FLISP, CPU time | " << ratio_text(cpu_speedup(all[kFlisp], all[kRrtStar])) << " | "
     << ratio_text(cpu_speedup(t3[kFlisp], t3[kRrtStar])) << " | |\n\n";

  md << "## Goals (issue 9; reported, not enforced)\n\n| goal | measured | |\n|---|---|---|\n";
  for (const Goal& g : goals(summary)) md << "| " << g.what << " | " << g.measured << " | " << (g.pass ? "PASS" : "MISS") << " |\n";
  md << "\nPlots: runtime_distributions.png (all scenarios, log time axis, as the paper's Fig. 16), "
     << "runtime_s<N>.png (histograms per planner), paths_s<N>.png (trial 0's paths, plan view), runtime_tunnel.png.\n";
  return md.str();
}

namespace {

class Json {
 public:
  std::string str() const { return out_.str(); }
  Json& raw(const std::string& text) { out_ << text; return *this; }
  Json& key(const std::string& k) { comma(); string_value(k); out_ << ":"; fresh_ = true; return *this; }
  Json& number(double v) {
    comma();
    if (std::isfinite(v)) out_ << std::setprecision(10) << v; else out_ << "null";
    return *this;
  }
  Json& text(const std::string& v) { comma(); string_value(v); return *this; }
  Json& boolean(bool v) { comma(); out_ << (v ? "true" : "false"); return *this; }
  Json& open(char bracket) { comma(); out_ << bracket; fresh_ = true; return *this; }
  Json& close(char bracket) { out_ << bracket; fresh_ = false; return *this; }

 private:
  void comma() {
    if (!fresh_) out_ << ",";
    fresh_ = false;
  }
  void string_value(const std::string& v) {
    out_ << '"';
    for (char c : v) {
      if (c == '"' || c == '\\') out_ << '\\' << c;
      else if (static_cast<unsigned char>(c) < 0x20) out_ << ' ';
      else out_ << c;
    }
    out_ << '"';
  }
  std::ostringstream out_;
  bool fresh_ = true;
};

void stats_json(Json& j, const std::string& name, const Stats& s) {
  j.key(name).open('{');
  j.key("count").number(static_cast<double>(s.count)).key("mean").number(s.mean).key("std").number(s.stddev);
  j.key("min").number(s.min).key("p25").number(s.p25).key("median").number(s.median).key("p75").number(s.p75);
  j.key("p99").number(s.p99).key("max").number(s.max);
  j.close('}');
}

void counts_json(Json& j, const std::map<std::string, std::size_t>& counts) {
  j.key("statuses").open('{');
  for (const auto& [status, n] : counts) j.key(status).number(static_cast<double>(n));
  j.close('}');
}

void planner_json(Json& j, const PlannerSummary& s) {
  j.open('{');
  j.key("frames").number(static_cast<double>(s.frames)).key("usable").number(static_cast<double>(s.usable));
  j.key("success").number(static_cast<double>(s.success)).key("success_percent").number(s.success_percent());
  counts_json(j, s.statuses);
  stats_json(j, "time_ms", s.time_ms);
  stats_json(j, "cpu_ms", s.cpu_ms);
  j.key("cpu_load_percent").number(s.cpu_load_percent).key("cpu_load_std_percent").number(s.cpu_load_std_percent);
  j.key("rss_rise_mib").number(s.rss_rise_mib).key("peak_rss_mib").number(s.peak_rss_mib);
  stats_json(j, "waypoints", s.waypoints);
  stats_json(j, "length_m", s.length_m);
  stats_json(j, "smoothness_rad", s.smoothness_rad);
  stats_json(j, "tortuosity", s.tortuosity);
  stats_json(j, "lateral_error_mean_m", s.lateral_mean_m);
  j.key("lateral_error_max_m").number(s.lateral_max_m);
  stats_json(j, "min_clearance_m", s.min_clearance_m);
  j.key("tightest").text(s.tightest);
  j.key("stage_median_ms").open('{');
  for (const auto& [stage, ms] : s.stage_median_ms) j.key(stage).number(ms);
  j.close('}');
  j.close('}');
}

void planners_json(Json& j, const std::array<PlannerSummary, kPlannerCount>& planners) {
  j.key("planners").open('{');
  for (int p = 0; p < kPlannerCount; ++p) {
    j.key(planner_key(p));
    planner_json(j, planners[p]);
  }
  j.close('}');
  j.key("speedup_vs_astar").number(speedup(planners[kFlisp], planners[kAstar]));
  j.key("speedup_vs_rrt_star").number(speedup(planners[kFlisp], planners[kRrtStar]));
  j.key("cpu_speedup_vs_astar").number(cpu_speedup(planners[kFlisp], planners[kAstar]));
  j.key("cpu_speedup_vs_rrt_star").number(cpu_speedup(planners[kFlisp], planners[kRrtStar]));
}

}  // namespace

std::string json_report(const CompareResults& results, const CompareSummary& summary, const std::string& command) {
  Json j;
  const CompareOptions& o = results.options;
  j.open('{');
  j.key("command").text(command).key("started_utc").text(results.started_utc).key("machine").text(results.machine);
  j.key("load_average").text(results.load_average).key("elapsed_s").number(results.elapsed_s);
  j.key("complete").boolean(results.complete).key("quick").boolean(o.quick).key("localization").text(kLocalization);
  j.key("planners").open('[');
  for (int p = 0; p < kPlannerCount; ++p) j.text(planner_key(p));
  j.close(']');
  j.key("rrt_budget_s").number(o.rrt_budget_s);
  j.key("table1").open('{').key("trials_per_scenario").number(o.table1_trials).key("scenarios").open('[');
  for (const CompareSummary::Scenario& s : summary.scenarios) {
    const CompareScenario& sc = *s.result->scenario;
    j.open('{').key("number").number(sc.number).key("name").text(sc.name).key("worlds").open('[');
    for (const std::string& w : sc.worlds) j.text(w);
    j.close(']');
    j.key("station_range_m").open('[').number(sc.station_from_m).number(sc.station_to_m).close(']');
    j.key("frames").number(static_cast<double>(s.result->frames.size()));
    j.key("paper").open('{').key("ugv_ms").number(sc.paper.ugv_ms).key("uav_ms").number(sc.paper.uav_ms);
    j.key("ugv_waypoints").number(sc.paper.ugv_waypoints).key("uav_waypoints").number(sc.paper.uav_waypoints);
    j.key("ugv_length_m").number(sc.paper.ugv_length_m).key("uav_length_m").number(sc.paper.uav_length_m).close('}');
    planners_json(j, s.planners);
    j.key("uav").open('{');
    counts_json(j, s.uav.statuses);
    stats_json(j, "time_ms", s.uav.time_ms);
    stats_json(j, "waypoints", s.uav.waypoints);
    stats_json(j, "length_m", s.uav.length_m);
    j.close('}').close('}');
  }
  j.close(']');
  j.key("all").open('{');
  planners_json(j, summary.table1_all);
  j.close('}').close('}');

  j.key("table3").open('{').key("world").text(kTunnelWorld).key("method").text(kTunnelMethod);
  j.key("trials").number(results.tunnel.trials).key("from_m").number(results.tunnel.from_m);
  j.key("to_m").number(results.tunnel.to_m).key("spacing_m").number(results.tunnel.spacing_m);
  j.key("frames").number(static_cast<double>(results.tunnel.frames.size()));
  planners_json(j, summary.tunnel);
  j.key("clean_trials").open('{');
  for (int p = 0; p < kPlannerCount; ++p) j.key(planner_key(p)).number(summary.tunnel_clean_trials[p]);
  j.close('}');
  j.key("paper").open('{');
  for (int p = 0; p < kPlannerCount; ++p) {
    const PaperTable3& t = paper_table3(p);
    j.key(planner_key(p)).open('{').key("success_percent").number(t.success_percent);
    j.key("smoothness_rad").number(t.smoothness_rad).key("tortuosity").number(t.tortuosity);
    j.key("latency_ms").number(t.latency_ms).key("latency_std_ms").number(t.latency_std_ms);
    j.key("cpu_percent").number(t.cpu_percent).key("ram_mb").number(t.ram_mb).close('}');
  }
  j.close('}').close('}');

  j.key("memory_probe_frames").number(results.tunnel.memory_probe_frames);
  j.key("failures").open('[');
  for (const Failure& f : failures(results)) {
    j.open('{').key("where").text(f.where).key("planner").text(planner_key(f.planner));
    j.key("station_m").number(f.frame->pose.station_m).key("lateral_m").number(f.frame->pose.lateral_m);
    j.key("time_s").number(f.frame->pose.time_s).key("seed").number(f.frame->pose.seed);
    j.key("status").text(f.sample->status).key("reason").text(f.sample->reason);
    j.key("min_clearance_m").number(f.sample->usable() ? f.sample->truth.min_clearance_m : NAN);
    j.key("nearest").text(f.sample->truth.nearest).close('}');
  }
  j.close(']');
  j.key("goals").open('[');
  for (const Goal& g : goals(summary)) j.open('{').key("goal").text(g.what).key("measured").text(g.measured).key("pass").boolean(g.pass).close('}');
  j.close(']');
  j.close('}');
  return j.str() + "\n";
}

}  // namespace flisp::bench

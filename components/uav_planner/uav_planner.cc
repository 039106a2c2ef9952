#include "components/uav_planner/uav_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/uav_planner/corridor_points.h"
#include "components/uav_planner/initial_path.h"
#include "components/uav_planner/path_check.h"

namespace flisp::uav {

namespace {

// Cells of the path grid: fine enough that its reach rounds up by at most 0.7 m.
constexpr double kGridCellM = 1.0;

// Remembered lintel points as an unorganized cloud, read in place.
ugv::CloudView remembered_view(const std::vector<Eigen::Vector3f>& points) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "x, y, z packed");
  constexpr std::size_t kStep = sizeof(Eigen::Vector3f);
  return ugv::CloudView::interleaved(points.data(), kStep, kStep * points.size(), 0, sizeof(float),
                                     2 * sizeof(float), 1, points.size(), false);
}

}  // namespace

const char* to_string(UavPlanStatus status) {
  switch (status) {
    case UavPlanStatus::ok: return "ok";
    case UavPlanStatus::shortened: return "shortened";
    case UavPlanStatus::blocked: return "blocked";
    case UavPlanStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path,
             const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
             const Eigen::Vector3d& up, const UavPlannerParams& params) {
  UavWorkspace workspace;
  return plan_with(ugv_path, centreline, cloud, up, {}, params, workspace);
}

UavPlan plan(const std::vector<Eigen::Vector3d>& ugv_path, const ugv::CloudView& cloud,
             const Eigen::Vector3d& up, const UavPlannerParams& params) {
  return plan(ugv_path, {}, cloud, up, params);
}

UavPlan plan_with(const std::vector<Eigen::Vector3d>& ugv_path,
                  const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
                  const Eigen::Vector3d& up, const std::vector<Eigen::Vector3f>& remembered_lintel,
                  const UavPlannerParams& params, UavWorkspace& workspace) {
  UavPlan plan;
  ugv::ScopedStageTimer total(plan.timings, "total");
  {
    ugv::ScopedStageTimer timer(plan.timings, "input");
    if (const std::string bad = params.validate(); !bad.empty()) {
      plan.reason = "parameters: " + bad;
      return plan;
    }
    if (const std::string bad = cloud.check(); !bad.empty()) {
      plan.reason = "cloud: " + bad;
      return plan;
    }
    if (const std::string bad = check_ugv_path(ugv_path, up); !bad.empty()) {
      // Too few UGV points is the UGV stopping: sound input, nothing to follow.
      const bool holding = ugv_path.size() < 2 && up.allFinite() && up.norm() >= 1e-6;
      plan.status = holding ? UavPlanStatus::blocked : UavPlanStatus::invalid_input;
      plan.reason = (holding ? "UAV holds: " : "UGV path: ") + bad;
      return plan;
    }
  }
  ReferencePaths& reference = workspace.reference;
  std::vector<Eigen::Vector3d> waypoints;
  {
    ugv::ScopedStageTimer timer(plan.timings, "reference");
    build_reference_paths(ugv_path, up, params.reference, reference);
    if (!centreline.empty()) {
      plan.centreline_problem = check_centreline(centreline, up);
      if (plan.centreline_problem.empty()) {
        plan.centreline_points = desired_from_centreline(centreline, params.reference, reference);
        if (plan.centreline_points == 0) {
          plan.centreline_problem = "the centreline crosses no waypoint's cross-section";
        }
      }
    }
    initial_path(reference, params.reference.comm_radius_m, waypoints);  // eq. (25)
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
      plan.projected_points += waypoints[i] != reference.points[i].desired;
    }
  }
  const SafetyParams& safety = params.safety;
  {
    ugv::ScopedStageTimer timer(plan.timings, "corridor");
    // Candidates move sideways within comm_radius_m of P_lowest and keep their
    // height; segments see points within corridor_radius_m. The UAV's heights:
    // from the lowest it may fly to the path's top (the gate's clearance above it
    // counted as corridor, so that the gate stage sees its lintel).
    const double reach = params.reference.comm_radius_m + safety.corridor_radius_m;
    workspace.grid.build(reference, reach, kGridCellM);
    double lowest_floor = INFINITY, top = -INFINITY;
    for (const ReferencePoint& p : reference.points) {
      lowest_floor = std::min(lowest_floor, p.floor.dot(reference.up));
    }
    for (const Eigen::Vector3d& w : waypoints) top = std::max(top, w.dot(reference.up));
    CorridorReach band;
    band.uav_u_min = lowest_floor + safety.min_flight_height_m;
    band.uav_u_max = top + std::max(0.0, safety.r_safe_m + params.gate.dive_margin_m -
                                              safety.corridor_radius_m);
    band.lateral_reach_m = params.reference.comm_radius_m;
    band.corridor_radius_m = safety.corridor_radius_m;
    const CorridorScan scan =
        gather_corridor_points(cloud, workspace.grid, reference.up, band, workspace.corridor);
    plan.non_finite_points = scan.non_finite;
    plan.corridor_rows_skipped = scan.rows_skipped;
    plan.corridor_points = workspace.corridor.size();
    if (!remembered_lintel.empty()) {
      // The same corridor test as the cloud's points, on the remembered ones as
      // an unorganized cloud; they follow the cloud's in E.
      gather_corridor_points(remembered_view(remembered_lintel), workspace.grid, reference.up, band,
                             workspace.remembered);
      workspace.corridor.insert(workspace.corridor.end(), workspace.remembered.begin(),
                                workspace.remembered.end());
      plan.remembered_points = workspace.remembered.size();
    }
  }
  {
    ugv::ScopedStageTimer timer(plan.timings, "gate");
    plan_gate_dive(reference, workspace.corridor, plan.corridor_points, safety, params.gate,
                   waypoints, plan.gate, plan.lintel_points_m);
  }
  {
    ugv::ScopedStageTimer timer(plan.timings, "neighbours");
    workspace.neighbours.build(reference, waypoints, workspace.corridor,
                               params.reference.comm_radius_m, safety.corridor_radius_m);
    plan.neighbour_points = workspace.neighbours.total();
  }
  {
    ugv::ScopedStageTimer timer(plan.timings, "optimise");
    plan.optimizer = optimise_path(reference, workspace.neighbours, params, waypoints, workspace.optimizer);
  }
  {
    ugv::ScopedStageTimer timer(plan.timings, "check");
    const PathCheck check =
        check_path(reference, waypoints, workspace.optimizer.segment_clearance_m, params);
    plan.status = UavPlanStatus::ok;
    if (!check.violation.empty()) {
      // The safe prefix, waypoints 0 .. kept - 1 (docs/uav_planner.md, "Safe
      // prefix"), is followed when at least safety.min_prefix_m long; stations
      // count from the first waypoint.
      const std::size_t kept = check.safe_waypoints;
      const double kept_m = kept >= 2 ? reference.points[kept - 1].station_m : 0.0;
      std::ostringstream why;
      if (kept < 2 || kept_m < safety.min_prefix_m) {
        if (check.clearance) {
          why << "no path keeps r_safe = " << safety.r_safe_m << " m from the obstacles: ";
        }
        why << check.violation << ", " << reference.points[kept].station_m
            << " m ahead; the safe part (" << kept_m << " m) is shorter than safety.min_prefix_m = "
            << safety.min_prefix_m << " m";
        plan.status = UavPlanStatus::blocked;
        plan.reason = why.str();
        return plan;
      }
      why << "path ends " << kept_m << " m ahead: " << check.violation << "; ";
      plan.status = UavPlanStatus::shortened;
      plan.reason = why.str();
      plan.truncated_at_m = kept_m;
      waypoints.resize(kept);
    }
  }
  plan.path_m = std::move(waypoints);
  std::ostringstream summary;
  summary << plan.path_m.size() << " waypoints, " << plan.corridor_points << " corridor points, "
          << plan.optimizer.moves << " moves in " << plan.optimizer.sweeps << " sweeps";
  if (plan.gate.dived_waypoints > 0) {
    summary << "; gate dive under a lintel " << plan.gate.lowest_lintel_height_m
            << " m above the floor, stations " << plan.gate.first_station_m << "-"
            << plan.gate.last_station_m << " m";
    if (plan.gate.remembered_lintel_points > 0) {
      summary << ", " << plan.gate.remembered_lintel_points << " of " << plan.gate.lintel_points
              << " lintel points remembered";
    }
  }
  if (plan.centreline_points > 0) {
    summary << "; P_h from the centreline at " << plan.centreline_points << " of " << reference.points.size()
            << " waypoints, " << plan.projected_points << " projected into the sphere (eq. 25)";
  } else if (!plan.centreline_problem.empty()) {
    summary << "; P_h from the UGV path: " << plan.centreline_problem;
  }
  plan.reason += summary.str();
  return plan;
}

UavPlanner::UavPlanner(const UavPlannerParams& params) : params_(params) {
  if (const std::string bad = params_.validate(); !bad.empty()) throw std::invalid_argument(bad);
}

UavPlan UavPlanner::plan(const std::vector<Eigen::Vector3d>& ugv_path,
                         const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
                         const Eigen::Vector3d& up) {
  return plan_with(ugv_path, centreline, cloud, up, {}, params_, workspace_);
}

UavPlan UavPlanner::plan(const std::vector<Eigen::Vector3d>& ugv_path,
                         const std::vector<Eigen::Vector3d>& centreline, const ugv::CloudView& cloud,
                         const Eigen::Vector3d& up,
                         const std::vector<Eigen::Vector3f>& remembered_lintel) {
  return plan_with(ugv_path, centreline, cloud, up, remembered_lintel, params_, workspace_);
}

UavPlan UavPlanner::plan(const std::vector<Eigen::Vector3d>& ugv_path, const ugv::CloudView& cloud,
                         const Eigen::Vector3d& up) {
  return plan(ugv_path, {}, cloud, up);
}

}  // namespace flisp::uav

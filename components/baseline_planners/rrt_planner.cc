#include "components/baseline_planners/rrt_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <sstream>

#include "components/baseline_planners/baseline_frame.h"
#include "components/baseline_planners/informed_ellipse_sampler.h"
#include "components/path_metrics/path_metrics.h"
#include "components/ugv_planner/param_check.h"

namespace flisp::baseline {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string RrtPlannerParams::validate() const {
  if (std::string problem = map.validate(); !problem.empty()) return problem;
  ugv::ParamCheck check("");
  check.range("horizon_m", horizon_m, 0.0, 500.0, "m", ugv::ParamCheck::open_low);
  check.range("max_planning_time_s", max_planning_time_s, 0.0, 3600.0, "s",
              ugv::ParamCheck::open_low);
  check.range("smoothness_threshold_rad", smoothness_threshold_rad, 0.0, 1e6, "rad",
              ugv::ParamCheck::open_low);
  check.range("range_m", range_m, 0.0, 1000.0, "m", ugv::ParamCheck::open_low);
  check.range("goal_tolerance_m", goal_tolerance_m, 0.0, 100.0, "m", ugv::ParamCheck::open_low);
  check.range("goal_bias", goal_bias, 0.0, 1.0);
  if (!check.ok()) return check.message();
  const double cells = static_cast<double>(window_for(map, horizon_m).size());
  check.require(cells <= kMaxGridCells,
                "the window of horizon_m = " + ugv::ParamCheck::number(horizon_m) +
                    " m at map.resolution_m = " + ugv::ParamCheck::number(map.resolution_m) +
                    " m has " + ugv::ParamCheck::number(cells) + " cells, more than " +
                    ugv::ParamCheck::number(kMaxGridCells));
  return check.message();
}

namespace {

using Clock = std::chrono::steady_clock;

// OMPL logs every solve() at info level; the planner reports through BaselinePlan.
void quieten_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

std::vector<Eigen::Vector2d> vertices_of(const og::PathGeometric& path) {
  std::vector<Eigen::Vector2d> xy;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* values = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    xy.emplace_back(values[0], values[1]);
  }
  return xy;
}

double smoothness_of(const std::vector<Eigen::Vector2d>& xy) {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& p : xy) points.emplace_back(p.x(), p.y(), 0.0);
  return metrics::path_smoothness(points);
}

double length_of(const std::vector<Eigen::Vector2d>& xy) {
  double length = 0.0;
  for (std::size_t i = 1; i < xy.size(); ++i) length += (xy[i] - xy[i - 1]).norm();
  return length;
}

// The planning problem over the map's free cells, and the planner on it.
struct Problem {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<og::InformedRRTstar> planner;
};

Problem make_problem(const LocalObstacleMap& map, const Eigen::Vector2d& goal,
                     const RrtPlannerParams& params) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.grid.origin_x_m);
  bounds.setHigh(0, map.grid.origin_x_m + map.grid.cols * map.grid.resolution_m);
  bounds.setLow(1, map.grid.origin_y_m);
  bounds.setHigh(1, map.grid.origin_y_m + map.grid.rows * map.grid.resolution_m);
  space->setBounds(bounds);

  Problem problem;
  problem.si = std::make_shared<ob::SpaceInformation>(space);
  problem.si->setStateValidityChecker([&map](const ob::State* state) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return map.free_at(values[0], values[1]);
  });
  // Edges are checked every half cell.
  problem.si->setStateValidityCheckingResolution(0.5 * map.grid.resolution_m /
                                                 space->getMaximumExtent());
  problem.si->setup();

  problem.pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  start[0] = 0.0;  // the vehicle: the LiDAR's origin
  start[1] = 0.0;
  problem.pdef->addStartState(start);
  problem.pdef->setGoal(std::make_shared<DiscGoal>(problem.si, goal, params.goal_tolerance_m));
  problem.pdef->setOptimizationObjective(
      std::make_shared<SeededPathLengthObjective>(problem.si, params.seed, params.goal_bias));

  problem.planner = std::make_shared<og::InformedRRTstar>(problem.si);
  problem.planner->setRange(params.range_m);
  problem.planner->setProblemDefinition(problem.pdef);
  problem.planner->setup();
  return problem;
}

// Runs Informed RRT* until a solution's S is under the threshold or the budget is
// spent: solve() returns at each improved solution (the intermediate-solution
// callback ends its termination condition), S is checked, and solve() resumes on
// the same tree.
void search(const LocalObstacleMap& map, const GoalChoice& goal, const RrtPlannerParams& params,
            BaselinePlan& plan) {
  quieten_ompl();
  Problem problem = make_problem(map, map.grid.centre(goal.goal), params);
  std::atomic<bool> improved{false};
  problem.pdef->setIntermediateSolutionCallback([&improved](const ob::Planner*,
                                                            const std::vector<const ob::State*>&,
                                                            const ob::Cost&) { improved = true; });
  const auto started = Clock::now();
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(params.max_planning_time_s));
  std::vector<Eigen::Vector2d> best;
  double best_smoothness = 0.0;
  bool smooth_enough = false;
  std::string planner_error;
  while (!smooth_enough && planner_error.empty() && Clock::now() < deadline) {
    improved = false;
    const double remaining_s = std::chrono::duration<double>(deadline - Clock::now()).count();
    problem.pdef->clearSolutionPaths();
    const ob::PlannerStatus solved = problem.planner->solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(remaining_s),
        ob::PlannerTerminationCondition([&improved] { return improved.load(); })));
    if (solved != ob::PlannerStatus::EXACT_SOLUTION &&
        solved != ob::PlannerStatus::APPROXIMATE_SOLUTION && solved != ob::PlannerStatus::TIMEOUT) {
      planner_error = solved.asString();  // e.g. an invalid start: solve() would not progress
    }
    if (!problem.pdef->hasExactSolution()) continue;
    best = vertices_of(*problem.pdef->getSolutionPath()->as<og::PathGeometric>());
    best_smoothness = smoothness_of(best);
    smooth_enough = best_smoothness < params.smoothness_threshold_rad;
  }
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - started).count();
  plan.search_effort = problem.planner->numIterations();

  std::ostringstream reason;
  reason << "Informed RRT*: ";
  if (best.empty()) {
    plan.status = ugv::PlanStatus::stopped;
    reason << "no path to the goal " << goal.goal_distance_m << " m away ";
    if (planner_error.empty()) {
      reason << "within " << params.max_planning_time_s << " s";
    } else {
      reason << "(OMPL: " << planner_error << ")";
    }
    reason << " (" << plan.search_effort << " iterations)";
    plan.reason = reason.str();
    return;
  }
  plan.smoothness_rad = best_smoothness;
  plan.length_m = length_of(best);
  plan.path_m = to_lidar_frame_on_floor(best, map);
  plan.status = smooth_enough ? ugv::PlanStatus::ok : ugv::PlanStatus::degraded;
  reason << plan.length_m << " m to the goal " << goal.goal_distance_m
         << " m away, S = " << best_smoothness << " rad " << (smooth_enough ? "<" : ">=") << " "
         << params.smoothness_threshold_rad << " rad after " << elapsed_s << " s ("
         << plan.search_effort << " iterations)";
  if (!smooth_enough) reason << ": the time budget ran out first";
  plan.reason = reason.str();
}

void plan_frame(const ugv::CloudView& cloud, const Eigen::Vector3d& specific_force_mps2,
                const RrtPlannerParams& params, BaselinePlan& plan) {
  if (std::string problem = params.validate(); !problem.empty()) {
    plan.reason = "parameters: " + problem;
    return;
  }
  LocalObstacleMap map;
  if (!map_frame(cloud, specific_force_mps2, params.map, params.horizon_m, map, plan)) return;
  ugv::ScopedStageTimer timer(plan.timings, "search");
  const std::optional<GoalChoice> goal =
      goal_of_frame(map, params.horizon_m, params.map.inflation_radius_m, plan);
  if (goal) search(map, *goal, params, plan);
}

}  // namespace

BaselinePlan plan_informed_rrt_star(const ugv::CloudView& cloud,
                                    const Eigen::Vector3d& specific_force_mps2,
                                    const RrtPlannerParams& params) {
  BaselinePlan plan;
  {
    ugv::ScopedStageTimer total(plan.timings, "total");
    plan_frame(cloud, specific_force_mps2, params, plan);
  }
  return plan;
}

}  // namespace flisp::baseline

#include "components/uav_planner/sampling_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/uav_planner/cost_terms.h"

namespace flisp::uav {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What one candidate at waypoint i costs: how far it violates r_safe (summed over
// its two segments) and J of eq. (27).
struct Score {
  double violation = 0.0;
  double cost = 0.0;
  bool better_than(const Score& other) const {
    constexpr double kTie = 1e-12;
    if (violation < other.violation - kTie) return true;
    if (violation > other.violation + kTie) return false;
    return cost < other.cost - kTie;
  }
};

// Scores the candidates of one waypoint i (the rest of the path fixed): J1 over
// its two segments, J2-J4 against its neighbours (eq. (27)-(33)).
class WaypointScorer {
 public:
  WaypointScorer(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                 const UavPlannerParams& params, const std::vector<Eigen::Vector3d>& path,
                 const std::vector<Eigen::Vector3d>& initial, std::size_t i)
      : neighbours_(neighbours), params_(params), path_(path), i_(i),
        // zeta_start the (already optimised) waypoint before, zeta_end the one
        // after; the path's ends use their own initial point.
        terms_(i > 0 ? path[i - 1] : initial[i], i + 1 < path.size() ? path[i + 1] : initial[i],
               reference.up) {}

  Score score(const Eigen::Vector3d& zeta) const {
    Score s;
    CostTerms terms;
    // J1, eq. (28)-(30), over the segments that meet at waypoint i.
    if (i_ > 0) add_segment(i_ - 1, path_[i_ - 1], zeta, s, terms);
    if (i_ + 1 < path_.size()) add_segment(i_, zeta, path_[i_ + 1], s, terms);
    terms.smoothness = terms_.smoothness(zeta);
    terms.progress = terms_.progress(zeta);
    terms.height = terms_.height(zeta);
    s.cost = total_cost(terms, params_.optimizer);
    return s;
  }

 private:
  void add_segment(std::size_t segment, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   Score& s, CostTerms& terms) const {
    // Points beyond the corridor radius (>= r_safe) add nothing to J1 or to the
    // violation: only nearer ones are searched for.
    const double d = neighbours_.nearest_distance(segment, a, b, params_.safety.corridor_radius_m);
    terms.safety += safety_cost(d, params_.safety.corridor_radius_m);
    s.violation += std::max(0.0, params_.safety.r_safe_m - d);
  }

  const SegmentNeighbours& neighbours_;
  const UavPlannerParams& params_;
  const std::vector<Eigen::Vector3d>& path_;
  std::size_t i_;
  NeighbourTerms terms_;
};

}  // namespace

void polar_candidate_offsets(double sample_radius_m, std::size_t samples, std::vector<double>& out) {
  out.clear();
  for (std::size_t k = 0; k < samples; ++k) {
    const double theta = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(samples);
    const double offset = sample_radius_m * std::sin(theta);
    // The projection maps theta and pi - theta to one point: keep it once.
    const bool seen = std::any_of(out.begin(), out.end(), [offset, sample_radius_m](double o) {
      return std::abs(o - offset) < 1e-9 * sample_radius_m;
    });
    if (!seen) out.push_back(offset);
  }
}

OptimizerReport optimise_path(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                              const UavPlannerParams& params, std::vector<Eigen::Vector3d>& waypoints) {
  OptimizerWorkspace workspace;
  return optimise_path(reference, neighbours, params, waypoints, workspace);
}

OptimizerReport optimise_path(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                              const UavPlannerParams& params, std::vector<Eigen::Vector3d>& waypoints,
                              OptimizerWorkspace& workspace) {
  OptimizerReport report;
  const std::size_t n = waypoints.size();
  workspace.initial.assign(waypoints.begin(), waypoints.end());
  // A waypoint's best candidate depends only on itself, its two neighbours and
  // the ring's radius: one that stayed when last scored at this radius, with
  // none of the three moved since, stays again and is not scored (`clock`
  // counts scorings; moved_at and scored_at hold the clock of each waypoint's
  // last move and scoring).
  workspace.moved_at.assign(n, 0);
  workspace.scored_at.assign(n, 0);
  workspace.scored_radius.assign(n, -1.0);
  std::size_t clock = 0;
  const auto unchanged_since = [&](std::size_t i, std::size_t when) {
    return workspace.moved_at[i] < when && (i == 0 || workspace.moved_at[i - 1] < when) &&
           (i + 1 == n || workspace.moved_at[i + 1] < when);
  };
  const OptimizerParams& o = params.optimizer;
  const double sphere_sq = params.reference.comm_radius_m * params.reference.comm_radius_m;
  std::vector<double>& offsets = workspace.offsets;
  double radius = o.initial_sample_radius_m;
  while (report.sweeps < o.max_iterations && radius >= o.min_sample_radius_m) {
    polar_candidate_offsets(radius, o.polar_samples, offsets);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (workspace.scored_radius[i] == radius && unchanged_since(i, workspace.scored_at[i])) continue;
      workspace.scored_at[i] = ++clock;
      workspace.scored_radius[i] = radius;
      const ReferencePoint& ref = reference.points[i];
      const WaypointScorer scorer(reference, neighbours, params, waypoints, workspace.initial, i);
      Eigen::Vector3d best = waypoints[i];
      Score best_score = scorer.score(best);
      ++report.evaluations;
      for (const double offset : offsets) {
        if (offset == 0.0) continue;  // zeta_0 itself, scored above
        const Eigen::Vector3d zeta = waypoints[i] + offset * ref.lateral;
        if ((zeta - ref.lowest).squaredNorm() > sphere_sq) continue;  // eq. (25)'s sphere
        const Score s = scorer.score(zeta);
        ++report.evaluations;
        if (s.better_than(best_score)) {
          best_score = s;
          best = zeta;
        }
      }
      if (best != waypoints[i]) {
        waypoints[i] = best;  // eq. (34)
        workspace.moved_at[i] = clock;
        ++moved;
      }
    }
    ++report.sweeps;
    report.moves += moved;
    if (moved == 0) radius *= o.sample_radius_shrink;  // dynamic sampling: a finer ring
  }
  report.min_clearance_m = kInfinity;
  workspace.segment_clearance_m.resize(n > 0 ? n - 1 : 0);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    workspace.segment_clearance_m[j] = neighbours.nearest_distance(j, waypoints[j], waypoints[j + 1]);
    report.min_clearance_m = std::min(report.min_clearance_m, workspace.segment_clearance_m[j]);
  }
  return report;
}

}  // namespace flisp::uav

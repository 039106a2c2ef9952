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

class WaypointScorer {
 public:
  WaypointScorer(const ReferencePaths& reference, const SegmentNeighbours& neighbours,
                 const UavPlannerParams& params, const std::vector<Eigen::Vector3d>& initial)
      : reference_(reference), neighbours_(neighbours), params_(params), initial_(initial) {}

  Score score(const std::vector<Eigen::Vector3d>& path, std::size_t i,
              const Eigen::Vector3d& zeta) const {
    const std::size_t n = path.size();
    Score s;
    CostTerms terms;
    // J1, eq. (28)-(30), over the segments that meet at waypoint i.
    if (i > 0) add_segment(i - 1, path[i - 1], zeta, s, terms);
    if (i + 1 < n) add_segment(i, zeta, path[i + 1], s, terms);
    // J2-J4 against the neighbours: zeta_start the (already optimised) waypoint
    // before, zeta_end the one after; the path's ends use their own initial point.
    const Eigen::Vector3d& start = i > 0 ? path[i - 1] : initial_[i];
    const Eigen::Vector3d& end = i + 1 < n ? path[i + 1] : initial_[i];
    terms.smoothness = smoothness_cost(zeta, start, end);
    terms.progress = progress_reward(zeta, start, end);
    terms.height = height_cost(zeta, start, reference_.up);
    s.cost = total_cost(terms, params_.optimizer);
    return s;
  }

 private:
  void add_segment(std::size_t segment, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   Score& s, CostTerms& terms) const {
    const double d = neighbours_.nearest_distance(segment, a, b);
    terms.safety += safety_cost(d, params_.safety.corridor_radius_m);
    s.violation += std::max(0.0, params_.safety.r_safe_m - d);
  }

  const ReferencePaths& reference_;
  const SegmentNeighbours& neighbours_;
  const UavPlannerParams& params_;
  const std::vector<Eigen::Vector3d>& initial_;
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
  OptimizerReport report;
  const std::vector<Eigen::Vector3d> initial = waypoints;
  const WaypointScorer scorer(reference, neighbours, params, initial);
  const OptimizerParams& o = params.optimizer;
  const double sphere_sq = params.reference.comm_radius_m * params.reference.comm_radius_m;
  std::vector<double> offsets;
  double radius = o.initial_sample_radius_m;
  while (report.sweeps < o.max_iterations && radius >= o.min_sample_radius_m) {
    polar_candidate_offsets(radius, o.polar_samples, offsets);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
      const ReferencePoint& ref = reference.points[i];
      Eigen::Vector3d best = waypoints[i];
      Score best_score = scorer.score(waypoints, i, best);
      ++report.evaluations;
      for (const double offset : offsets) {
        if (offset == 0.0) continue;  // zeta_0 itself, scored above
        const Eigen::Vector3d zeta = waypoints[i] + offset * ref.lateral;
        if ((zeta - ref.lowest).squaredNorm() > sphere_sq) continue;  // eq. (25)'s sphere
        const Score s = scorer.score(waypoints, i, zeta);
        ++report.evaluations;
        if (s.better_than(best_score)) {
          best_score = s;
          best = zeta;
        }
      }
      if (best != waypoints[i]) {
        waypoints[i] = best;  // eq. (34)
        ++moved;
      }
    }
    ++report.sweeps;
    report.moves += moved;
    if (moved == 0) radius *= o.sample_radius_shrink;  // dynamic sampling: a finer ring
  }
  report.min_clearance_m = kInfinity;
  for (std::size_t j = 0; j + 1 < waypoints.size(); ++j) {
    report.min_clearance_m =
        std::min(report.min_clearance_m, neighbours.nearest_distance(j, waypoints[j], waypoints[j + 1]));
  }
  return report;
}

}  // namespace flisp::uav

#include "components/ugv_planner/lateral_avoidance.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Clearances are compared with this slack against rounding (positions at exactly
// W_v/2 + M_s from an obstacle are clear).
constexpr double kClearanceSlack_m = 1e-9;

// A cluster's obstacle points in the corridor (stage 7): their arc extent, and the
// sum and count of their lateral offsets from the path (where the cluster stands).
struct Core {
  double start_m;
  double end_m;
  double lateral_sum_m = 0.0;
  std::size_t points = 0;

  void add(const Core& other) {
    start_m = std::min(start_m, other.start_m);
    end_m = std::max(end_m, other.end_m);
    lateral_sum_m += other.lateral_sum_m;
    points += other.points;
  }
};

// The blocked segments' obstacle points, split at gaps > merge_gap_m along the path.
std::vector<Core> cores_from_detection(const ObstacleDetection& detection, std::size_t min_points,
                                       double merge_gap_m) {
  std::vector<std::pair<double, double>> hits;  // (arc length, lateral offset)
  for (std::size_t i = 0; i < detection.segment_hits.size(); ++i) {
    if (detection.segment_hits[i].size() < min_points) continue;
    for (const std::size_t k : detection.segment_hits[i])
      if (k < detection.points.size())
        hits.emplace_back(detection.points[k].arc_length_m, detection.points[k].lateral_offset_m);
  }
  std::sort(hits.begin(), hits.end());
  std::vector<Core> cores;
  for (const auto& [s, lateral] : hits) {
    if (!std::isfinite(s) || !std::isfinite(lateral)) continue;
    if (cores.empty() || s - cores.back().end_m > merge_gap_m)
      cores.push_back({s, s, lateral, 1});
    else
      cores.back().add({s, s, lateral, 1});
  }
  return cores;
}

// Sorts cores and merges those closer than merge_gap_m.
void merge_cores(std::vector<Core>& cores, double merge_gap_m) {
  std::sort(cores.begin(), cores.end(),
            [](const Core& a, const Core& b) { return a.start_m < b.start_m; });
  std::vector<Core> merged;
  for (const Core& c : cores) {
    if (!merged.empty() && c.start_m - merged.back().end_m <= merge_gap_m)
      merged.back().add(c);
    else
      merged.push_back(c);
  }
  cores = merged;
}

// The side of a cluster to pass it on: the side the vehicle is on, +1 left, -1
// right, 0 when it is within kSideDeadband_m of the cluster's mean lateral position
// (either side). Both are from the axis as stage 8 sees it: the cluster relative to
// the path to drive (pose-corrected, eq. 24), so a vehicle turning towards one side
// sees the cluster further to the other. Eq. (19) is symmetric about the axis: for an
// obstacle on it the two sides are near equally bright and the choice flipped from
// frame to frame, while the vehicle, already moving to one side, got paths to the
// other and crawled.
constexpr double kSideDeadband_m = 0.1;
int passing_side(const Core& core, const FloorCrossSection& section) {
  if (core.points == 0) return 0;
  const double cluster = section.path_offset_from_axis_m +
                         core.lateral_sum_m / static_cast<double>(core.points);
  const double vehicle = section.vehicle_offset_from_axis_m;
  if (std::abs(vehicle - cluster) <= kSideDeadband_m) return 0;
  return vehicle > cluster ? 1 : -1;
}

// The other side closed: points every required clearance from the cluster's mean
// position to beyond the interval's end on that side, so no position there is clear
// (between two of them the clearance is half of what is needed).
std::vector<double> closing_other_side(double cluster_m, int side, double limit_m,
                                       double required_m) {
  std::vector<double> closed;
  const double end = -side * (limit_m + required_m);
  for (double y = cluster_m; side > 0 ? y > end : y < end; y -= side * required_m) {
    closed.push_back(y);
  }
  closed.push_back(end);
  return closed;
}

// Path points [first, last] covering [start_m, end_m]: arc[first] <= start, arc[last] >= end
// (clamped to the path).
std::pair<std::size_t, std::size_t> covering_points(const PathFrame& frame, double start_m,
                                                    double end_m) {
  const std::vector<double>& arc = frame.arc_m;
  const std::size_t n = arc.size();
  std::size_t first = static_cast<std::size_t>(
      std::upper_bound(arc.begin(), arc.end(), start_m) - arc.begin());
  first = first == 0 ? 0 : first - 1;
  std::size_t last = static_cast<std::size_t>(
      std::lower_bound(arc.begin(), arc.end(), end_m) - arc.begin());
  last = std::min(last, n - 1);
  return {first, std::max(first, last)};
}

// Lateral range [lo, hi] of the offset profile over arc lengths [a, b] (linear between
// points); `moved` is false when every offset involved is 0.
struct Range {
  double lo = kInf;
  double hi = -kInf;
  bool moved = false;
};
Range offsets_over(const PathFrame& frame, const std::vector<double>& offsets, double a, double b) {
  const std::vector<double>& arc = frame.arc_m;
  const std::size_t n = arc.size();
  Range r;
  const auto add = [&](double v) {
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
    if (v != 0.0) r.moved = true;
  };
  const auto at = [&](double s) {
    if (s <= arc.front()) return offsets.front();
    if (s >= arc.back()) return offsets.back();
    const std::size_t k = frame.segment_at(s);
    const double length = arc[k + 1] - arc[k];
    const double f = length > 0.0 ? (s - arc[k]) / length : 0.0;
    return offsets[k] + f * (offsets[k + 1] - offsets[k]);
  };
  add(at(a));
  add(at(b));
  const auto from = std::upper_bound(arc.begin(), arc.end(), a) - arc.begin();
  for (auto i = static_cast<std::size_t>(from); i < n && arc[i] < b; ++i) add(offsets[i]);
  return r;
}

std::string describe_cluster(const AvoidedCluster& c) {
  std::ostringstream out;
  out.precision(3);
  out << "obstacle at " << c.obstacle_start_m << "-" << c.obstacle_end_m << " m along the path";
  return out.str();
}

}  // namespace

std::string LateralAvoidanceParams::validate() const {
  for (const std::string& part : {firefly.validate(), smoothing.validate(), gather.validate()})
    if (!part.empty()) return part;
  ParamCheck check("avoidance");
  check.range("vehicle_length_m", vehicle_length_m, 0.0, 50.0, "m", ParamCheck::open_low);
  check.range("along_margin_m", along_margin_m, 0.0, 50.0, "m");
  check.range("cluster_merge_gap_m", cluster_merge_gap_m, 0.0, 1000.0, "m");
  check.require(min_points_to_block >= 1, "avoidance.min_points_to_block = 0 is outside [1, inf)");
  check.count("max_rounds", max_rounds, 1, 100);
  return check.message();
}

const char* to_string(AvoidanceStatus status) {
  switch (status) {
    case AvoidanceStatus::ok:
      return "ok";
    case AvoidanceStatus::no_obstacles:
      return "no_obstacles";
    case AvoidanceStatus::infeasible:
      return "infeasible";
    case AvoidanceStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

LateralAvoidance avoid_obstacles(const CloudView& cloud, const std::vector<Eigen::Vector3d>& floor_path,
                                 const Eigen::Vector3d& up, const ObstacleDetection& detection,
                                 const FloorCrossSection& section,
                                 const LateralAvoidanceParams& params) {
  LateralAvoidance result;
  const auto refuse = [&](AvoidanceStatus status, const std::string& reason) {
    result.status = status;
    result.reason = reason;
    result.path_m.clear();
    result.offsets_m.clear();
    return result;
  };
  if (const std::string bad = params.validate(); !bad.empty())
    return refuse(AvoidanceStatus::invalid_input, "parameters: " + bad);
  if (const std::string bad = section.validate(); !bad.empty())
    return refuse(AvoidanceStatus::invalid_input, bad);
  if (!(up.allFinite() && up.norm() > 0.0))
    return refuse(AvoidanceStatus::invalid_input, "up must be finite and non-zero");
  if (floor_path.size() < 2)
    return refuse(AvoidanceStatus::invalid_input, "the path needs at least 2 points");
  for (std::size_t i = 0; i < floor_path.size(); ++i) {
    if (!floor_path[i].allFinite()) {
      std::ostringstream out;
      out << "path[" << i << "] is not finite";
      return refuse(AvoidanceStatus::invalid_input, out.str());
    }
  }
  const std::size_t n = floor_path.size();
  std::vector<Core> cores =
      cores_from_detection(detection, params.min_points_to_block, params.cluster_merge_gap_m);
  if (cores.empty()) {
    result.status = AvoidanceStatus::no_obstacles;
    result.reason = "no blocked segment";
    result.path_m = floor_path;
    result.offsets_m.assign(n, 0.0);
    return result;
  }
  if (!cloud.empty() && !cloud.check().empty())
    return refuse(AvoidanceStatus::invalid_input, "cloud: " + cloud.check());
  const PathFrame frame = make_path_frame(floor_path, up);
  if (!frame.monotone)
    return refuse(AvoidanceStatus::invalid_input,
                  "the path doubles back along its overall direction (or repeats a point)");

  // Everything standing on the floor across the drivable width: every point the vehicle
  // plus its buffer can reach at a position allowed by eq. (17)-(18).
  const FireflyParams& fp = params.firefly;
  const double required = fp.required_clearance_m();
  const double limit = LateralCost({}, section.radius_m, fp).limit_m();
  const double a = section.path_offset_from_axis_m;
  const double reach = params.reach_m();
  const std::vector<LateralObstaclePoint> gathered = gather_lateral_obstacles(
      cloud, frame, section, params.gather, -2.0 * reach, frame.length_m() + 2.0 * reach,
      -limit - required - a, limit + required - a);
  result.gathered_points = gathered.size();
  const auto arc_less = [](const LateralObstaclePoint& p, double s) { return p.arc_length_m < s; };

  const std::size_t checked = std::min(n, detection.checked_path_points);
  std::vector<double> offsets(n, 0.0);
  for (std::size_t round = 1; round <= params.max_rounds; ++round) {
    result.rounds = round;
    // Clusters whose held stretches would share path points become one.
    merge_cores(cores, params.cluster_merge_gap_m);
    for (bool merged = true; merged && cores.size() > 1;) {
      merged = false;
      for (std::size_t k = 0; k + 1 < cores.size(); ++k) {
        const auto left = covering_points(frame, cores[k].start_m - reach, cores[k].end_m + reach);
        const auto right =
            covering_points(frame, cores[k + 1].start_m - reach, cores[k + 1].end_m + reach);
        if (left.second >= right.first) {
          cores[k].end_m = std::max(cores[k].end_m, cores[k + 1].end_m);
          cores.erase(cores.begin() + static_cast<std::ptrdiff_t>(k + 1));
          merged = true;
          break;
        }
      }
    }

    result.clusters.clear();
    std::vector<PinnedStretch> pins;
    for (std::size_t k = 0; k < cores.size(); ++k) {
      AvoidedCluster c;
      c.obstacle_start_m = cores[k].start_m;
      c.obstacle_end_m = cores[k].end_m;
      c.stretch_start_m = cores[k].start_m - reach;
      c.stretch_end_m = cores[k].end_m + reach;
      std::tie(c.first_point, c.last_point) =
          covering_points(frame, c.stretch_start_m, c.stretch_end_m);
      // Points alongside the vehicle anywhere on the stretch.
      const auto begin = std::lower_bound(gathered.begin(), gathered.end(),
                                          c.stretch_start_m - reach, arc_less);
      const auto end =
          std::lower_bound(begin, gathered.end(), std::nextafter(c.stretch_end_m + reach, kInf), arc_less);
      std::vector<double> from_axis;
      for (auto it = begin; it != end; ++it) from_axis.push_back(a + it->lateral_offset_m);
      c.obstacle_points = from_axis.size();
      LateralCost cost(from_axis, section.radius_m, fp);
      const LateralOptimum widest = cost.widest_gap();
      c.widest_gap_y_m = widest.y_m;
      c.widest_gap_clearance_m = widest.clearance_m;
      LateralOptimum clear = cost.best_clear_position();
      // On the vehicle's side of the cluster when a clear position exists there.
      c.side = passing_side(cores[k], section);
      if (c.side != 0 && clear.found) {
        const double centre = a + cores[k].lateral_sum_m / static_cast<double>(cores[k].points);
        for (const double y : closing_other_side(centre, c.side, limit, required))
          from_axis.push_back(y);
        LateralCost sided(std::move(from_axis), section.radius_m, fp);
        const LateralOptimum sided_clear = sided.best_clear_position();
        if (sided_clear.found) {
          cost = std::move(sided);
          clear = sided_clear;
        } else {
          c.side = 0;
        }
      }
      if (!cost.has_interval() || !clear.found) {
        result.clusters.push_back(c);
        std::ostringstream out;
        out.precision(3);
        out << describe_cluster(c) << " (lateral ";
        if (c.obstacle_points > 0)
          out << cost.offsets_m().front() << " to " << cost.offsets_m().back();
        out << " m from the axis): no position within |y| <= " << limit
            << " m (eq. 17-18) clears it by W_v/2 + M_s = " << required << " m";
        if (widest.found)
          out << "; the widest gap gives " << widest.clearance_m << " m at y = " << widest.y_m << " m";
        return refuse(AvoidanceStatus::infeasible, out.str());
      }
      FireflyParams seeded = fp;
      seeded.seed = fp.seed + k;
      const FireflyResult fa = run_firefly(cost, seeded);  // Algorithm 2
      LateralOptimum chosen = fa.best;
      if (!(fa.best.found && fa.best.clearance_m >= required - kClearanceSlack_m)) {
        chosen = clear;
        c.exact_fallback = true;
      }
      c.y_best_m = chosen.y_m;
      c.offset_m = chosen.y_m - a;
      c.clearance_m = chosen.clearance_m;
      c.brightness = chosen.brightness;
      c.iterations = fa.iterations;
      c.moves = fa.moves;
      c.stop = fa.stop;
      result.clusters.push_back(c);
      pins.push_back({c.first_point, c.last_point, c.offset_m});
    }
    offsets = smooth_avoidance_offsets(n, pins, checked, params.smoothing);

    // Check the smoothed path against every gathered point alongside a moved part of it.
    result.min_clearance_m = kInf;
    std::vector<Core> added;
    const LateralObstaclePoint* worst = nullptr;
    double worst_clearance = kInf;
    for (const LateralObstaclePoint& p : gathered) {
      const Range r =
          offsets_over(frame, offsets, p.arc_length_m - reach, p.arc_length_m + reach);
      if (!r.moved) continue;
      const double u = p.lateral_offset_m;
      const double clearance = u < r.lo ? r.lo - u : (u > r.hi ? u - r.hi : 0.0);
      result.min_clearance_m = std::min(result.min_clearance_m, clearance);
      if (clearance >= required - kClearanceSlack_m) continue;
      if (clearance < worst_clearance) {
        worst_clearance = clearance;
        worst = &p;
      }
      bool inside = false;
      for (const Core& core : cores)
        if (p.arc_length_m >= core.start_m && p.arc_length_m <= core.end_m) inside = true;
      if (!inside) added.push_back({p.arc_length_m, p.arc_length_m});
    }
    if (worst == nullptr) break;
    if (added.empty() || round == params.max_rounds) {
      std::ostringstream out;
      out.precision(3);
      out << "after " << round << " round(s) the avoiding path still passes " << worst_clearance
          << " m (< W_v/2 + M_s = " << required << " m) from a point " << worst->arc_length_m
          << " m along the path, " << worst->lateral_offset_m << " m from it";
      return refuse(AvoidanceStatus::infeasible, out.str());
    }
    cores.insert(cores.end(), added.begin(), added.end());
  }

  result.offsets_m = offsets;
  result.path_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    result.path_m[i] = floor_path[i] + offsets[i] * frame.lateral[i] +
                       section.rise_from_path_m(offsets[i]) * frame.up;
  }
  result.status = AvoidanceStatus::ok;
  std::ostringstream out;
  out.precision(3);
  out << result.clusters.size() << " obstacle cluster(s) passed:";
  for (const AvoidedCluster& c : result.clusters) {
    out << " " << c.obstacle_start_m << "-" << c.obstacle_end_m << " m at " << std::showpos
        << c.offset_m << std::noshowpos << " m (clearance " << c.clearance_m << " m, "
        << c.iterations << " iterations" << (c.exact_fallback ? ", exact fallback" : "") << ");";
  }
  out << " " << result.gathered_points << " points across the drivable width";
  result.reason = out.str();
  return result;
}

}  // namespace flisp::ugv

#include "components/ugv_planner/path_pruning.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>  // cross()

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr double kHalfPi = 1.5707963267948966;
// Cone axes closer than this (rad) are taken as one axis (the lens construction needs
// the direction from one axis to the other).
constexpr double kSameAxis_rad = 1e-12;

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));  // accurate near 0 and pi, unlike acos
}

// Directions from the run's anchor along which a segment passes within the tolerance
// of every point removed since it: a circular cone (axis, half_angle) inside the exact
// set, or none at all (empty). `bounded` is false before the first removed point.
struct DirectionCone {
  bool bounded = false;
  bool empty = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double half_angle_rad = 0.0;

  bool contains(const Eigen::Vector3d& direction) const {
    if (!bounded) return true;
    return !empty && angle_between(axis, direction) <= half_angle_rad;
  }

  // Replaces this cone by a circular cone inside its intersection with (v, beta).
  void intersect(const Eigen::Vector3d& v, double beta) {
    if (!bounded) {
      bounded = true;
      axis = v;
      half_angle_rad = beta;
      return;
    }
    if (empty) return;
    const double alpha = half_angle_rad;
    const double gamma = angle_between(axis, v);
    if (gamma + beta <= alpha) {  // (v, beta) lies inside this cone
      axis = v;
      half_angle_rad = beta;
    } else if (gamma + alpha <= beta) {  // this cone lies inside (v, beta)
    } else if (gamma >= alpha + beta) {  // disjoint
      empty = true;
    } else if (gamma < kSameAxis_rad) {
      // Within rounding of coaxial: (axis, min - gamma) is inside both.
      half_angle_rad = std::max(0.0, std::min(alpha, beta) - gamma);
    } else {
      // The lens spans [gamma - beta, alpha] along the arc from axis towards v; the
      // cone on its middle with half its width is inside both (triangle inequality).
      const double rho = 0.5 * (alpha + beta - gamma);
      const double t = 0.5 * (gamma - beta + alpha);
      const Eigen::Vector3d across = (v - axis.dot(v) * axis).normalized();
      axis = (std::cos(t) * axis + std::sin(t) * across).normalized();
      half_angle_rad = rho;
    }
  }
};

// The points removed since the anchor: their cone and their largest distance from it.
struct Run {
  DirectionCone cone;
  double max_distance_m = 0.0;

  // Whether the segment anchor -> anchor + offset serves every point of the run.
  bool serves(const Eigen::Vector3d& offset, double length_m) const {
    if (!cone.bounded) return true;
    if (length_m < max_distance_m) return false;  // a projection could fall beyond c
    return length_m > 0.0 && cone.contains(offset / length_m);
  }

  void add(const Eigen::Vector3d& offset, double tolerance_m) {
    const double d = offset.norm();
    if (d == 0.0) return;  // on the anchor: served by every segment from it
    max_distance_m = std::max(max_distance_m, d);
    const double half_angle = d <= tolerance_m ? kHalfPi : std::asin(tolerance_m / d);
    cone.intersect(offset / d, half_angle);
  }
};

// The prototype's test of p against the segment a -> a + e (length squared e2):
// within the tolerance, projecting inside. A degenerate segment is the point a.
bool near_segment(const Eigen::Vector3d& p_minus_a, const Eigen::Vector3d& e, double e2,
                  double tolerance_m) {
  if (e2 == 0.0) return p_minus_a.norm() <= tolerance_m;
  const double t = p_minus_a.dot(e) / e2;
  if (t < 0.0 || t > 1.0) return false;
  return (p_minus_a - t * e).norm() <= tolerance_m;
}

}  // namespace

std::string PathPruningParams::validate() const {
  ParamCheck check("path_pruning");
  check.range("collinear_tolerance_m", collinear_tolerance_m, 0.0, 10.0, "m");
  return check.message();
}

PathPruning prune_collinear_points(const std::vector<Eigen::Vector3d>& path_m,
                                   const PathPruningParams& params) {
  PathPruning result;
  if (std::string bad = params.validate(); !bad.empty()) {
    result.reason = "parameters: " + bad;
    return result;
  }
  for (std::size_t i = 0; i < path_m.size(); ++i) {
    if (!path_m[i].allFinite()) {
      std::ostringstream out;
      out << "path point " << i << " = (" << path_m[i].transpose() << ") is not finite";
      result.reason = out.str();
      return result;
    }
  }
  result.valid = true;
  const std::size_t n = path_m.size();
  if (n <= 2) {
    result.path_m = path_m;
    for (std::size_t i = 0; i < n; ++i) result.kept.push_back(i);
    return result;
  }

  const double tolerance = params.collinear_tolerance_m;
  result.kept.push_back(0);
  std::size_t anchor = 0;
  Run run;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector3d& a = path_m[anchor];
    const Eigen::Vector3d e = path_m[i + 1] - a;
    const Eigen::Vector3d offset = path_m[i] - a;
    const double e2 = e.squaredNorm();
    // A degenerate segment (c on a) is the point a: it serves a run within tolerance of a.
    const bool run_served =
        e2 == 0.0 ? run.max_distance_m <= tolerance : run.serves(e, std::sqrt(e2));
    if (run_served && near_segment(offset, e, e2, tolerance)) {
      run.add(offset, tolerance);  // removed
    } else {
      result.kept.push_back(i);
      anchor = i;
      run = Run{};
    }
  }
  result.kept.push_back(n - 1);

  result.path_m.reserve(result.kept.size());
  for (std::size_t k : result.kept) result.path_m.push_back(path_m[k]);
  return result;
}

}  // namespace flisp::ugv

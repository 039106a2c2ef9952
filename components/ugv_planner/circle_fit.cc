#include "components/ugv_planner/circle_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "components/ugv_planner/counter_random.h"

namespace flisp::ugv {

namespace {

// The three points of a candidate must span a triangle of at least this doubled
// area (m^2): nearly collinear points give a circle of any radius.
constexpr double kMinDoubledAreaM2 = 1e-3;

bool selected(const std::vector<std::uint8_t>& mask, std::size_t i) {
  return mask.empty() || mask[i] != 0;
}

// Points within `tolerance` of the circle, by squared distances (no square root),
// counted on either side of its centre (u below or above the centre's).
struct InlierCount {
  std::size_t low = 0;
  std::size_t high = 0;
  std::size_t total() const { return low + high; }
  std::size_t fewer_side() const { return std::min(low, high); }
};
InlierCount count_inliers(const std::vector<Eigen::Vector2d>& points, const Circle& circle,
                          double tolerance, std::vector<std::uint8_t>* inlier) {
  const double lo = std::max(0.0, circle.radius - tolerance);
  const double lo_sq = lo * lo;
  const double hi_sq = (circle.radius + tolerance) * (circle.radius + tolerance);
  InlierCount count;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d_sq = (points[i] - circle.centre).squaredNorm();
    const bool in = d_sq >= lo_sq && d_sq <= hi_sq;
    if (inlier != nullptr) (*inlier)[i] = in ? 1 : 0;
    const bool high = points[i].x() > circle.centre.x();
    count.low += in && !high ? 1 : 0;
    count.high += in && high ? 1 : 0;
  }
  return count;
}

// A candidate is better when more points lie on it on its less-populated side: a
// tunnel seen from inside has walls on both sides, while a circle through one
// wall and clutter beside it (a gate's opening) has points on one side only.
bool better(const InlierCount& a, const InlierCount& b) {
  return a.fewer_side() != b.fewer_side() ? a.fewer_side() > b.fewer_side()
                                          : a.total() > b.total();
}

// Gauss-Newton iterations of the fixed-radius refit, and the step that ends them.
constexpr int kFixedRadiusIterations = 10;
constexpr double kFixedRadiusConvergenceM = 1e-6;

// The refit may lose this fraction of the candidate's score (least squares moves
// the circle off the marginal inliers a candidate through 2-3 points holds).
constexpr double kRefitKeepFraction = 0.9;

}  // namespace

Circle fit_circle(const std::vector<Eigen::Vector2d>& points,
                  const std::vector<std::uint8_t>& mask) {
  Circle circle;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!selected(mask, i)) continue;
    mean += points[i];
    ++count;
  }
  if (count < 3) return circle;
  mean /= static_cast<double>(count);
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!selected(mask, i)) continue;
    const Eigen::Vector2d d = points[i] - mean;
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    normal.noalias() += row * row.transpose();
    rhs -= row * d.squaredNorm();
  }
  const Eigen::Vector3d s = normal.ldlt().solve(rhs);
  if (!s.allFinite()) return circle;
  const Eigen::Vector2d centre(-0.5 * s(0), -0.5 * s(1));
  const double radius_sq = centre.squaredNorm() - s(2);
  if (!(radius_sq > 0.0)) return circle;
  circle.ok = true;
  circle.centre = centre + mean;
  circle.radius = std::sqrt(radius_sq);
  return circle;
}

Circle circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c) {
  Circle circle;
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  const double doubled_area = ab.x() * ac.y() - ab.y() * ac.x();
  if (!(std::abs(doubled_area) >= kMinDoubledAreaM2)) return circle;
  // The circumcentre relative to a: perpendicular bisectors of ab and ac.
  const double ab_sq = ab.squaredNorm();
  const double ac_sq = ac.squaredNorm();
  const Eigen::Vector2d offset((ac.y() * ab_sq - ab.y() * ac_sq) / (2.0 * doubled_area),
                               (ab.x() * ac_sq - ac.x() * ab_sq) / (2.0 * doubled_area));
  circle.ok = offset.allFinite();
  circle.centre = a + offset;
  circle.radius = offset.norm();
  return circle;
}

Circle fit_circle_of_radius(const std::vector<Eigen::Vector2d>& points,
                            const std::vector<std::uint8_t>& mask, const Circle& start) {
  // Gauss-Newton on min sum (|p - c| - r)^2 over the centre c, r fixed: the
  // residual's gradient in c is -(p - c) / |p - c|.
  Circle circle = start;
  for (int iteration = 0; iteration < kFixedRadiusIterations; ++iteration) {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    std::size_t count = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!selected(mask, i)) continue;
      const Eigen::Vector2d d = points[i] - circle.centre;
      const double length = d.norm();
      if (!(length > 0.0)) continue;
      const Eigen::Vector2d gradient = -d / length;
      normal.noalias() += gradient * gradient.transpose();
      rhs -= gradient * (length - start.radius);
      ++count;
    }
    if (count < 3) return Circle{};
    const Eigen::Vector2d step = normal.ldlt().solve(rhs);
    if (!step.allFinite()) return Circle{};
    circle.centre += step;
    if (step.norm() < kFixedRadiusConvergenceM) break;
  }
  circle.ok = circle.centre.allFinite();
  return circle;
}

std::vector<Circle> circles_of_radius_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                              double radius) {
  std::vector<Circle> circles;
  const Eigen::Vector2d chord = b - a;
  const double half = 0.5 * chord.norm();
  if (!(half > 0.0) || half > radius) return circles;
  const Eigen::Vector2d middle = 0.5 * (a + b);
  const Eigen::Vector2d across = Eigen::Vector2d(-chord.y(), chord.x()) / (2.0 * half);
  const double rise = std::sqrt(radius * radius - half * half);
  for (const double side : {1.0, -1.0}) circles.push_back({true, middle + side * rise * across, radius});
  return circles;
}

ConsensusCircle fit_circle_consensus(const std::vector<Eigen::Vector2d>& points,
                                     const ConsensusCircleParams& params) {
  ConsensusCircle result;
  const std::size_t n = points.size();
  if (n < 3) return result;
  auto draw = [&](std::uint64_t k) {
    return std::min(n - 1, static_cast<std::size_t>(unit_random(params.seed, k) *
                                                    static_cast<double>(n)));
  };
  Circle best;
  InlierCount best_count;
  auto score = [&](const Circle& candidate) {
    if (!candidate.ok || (params.inside - candidate.centre).norm() >= candidate.radius) return;
    const InlierCount count = count_inliers(points, candidate, params.inlier_tolerance_m, nullptr);
    if (better(count, best_count)) {
      best = candidate;
      best_count = count;
    }
  };
  for (std::size_t s = 0; s < params.samples; ++s) {
    const std::size_t i = draw(3 * s), j = draw(3 * s + 1), k = draw(3 * s + 2);
    if (i == j) continue;
    if (params.fixed_radius_m > 0.0) {
      for (const Circle& c : circles_of_radius_through(points[i], points[j], params.fixed_radius_m)) {
        score(c);
      }
      continue;
    }
    if (j == k || i == k) continue;
    const Circle candidate = circle_through(points[i], points[j], points[k]);
    if (candidate.radius < params.min_radius_m || candidate.radius > params.max_radius_m) continue;
    score(candidate);
  }
  if (!best.ok) return result;
  result.circle = best;
  result.inlier.assign(n, 0);
  InlierCount count = count_inliers(points, best, params.inlier_tolerance_m, &result.inlier);
  // Two rounds: least squares on the consensus set, then the set the refit defines,
  // as long as the refit keeps the consensus (a short arc of inliers can refit to
  // a circle that holds only it).
  std::vector<std::uint8_t> refit_inlier(n, 0);
  for (int round = 0; round < 2; ++round) {
    const Circle refit = params.fixed_radius_m > 0.0
                             ? fit_circle_of_radius(points, result.inlier, result.circle)
                             : fit_circle(points, result.inlier);
    if (!refit.ok || (params.inside - refit.centre).norm() >= refit.radius) break;
    const InlierCount refit_count =
        count_inliers(points, refit, params.inlier_tolerance_m, &refit_inlier);
    if (static_cast<double>(refit_count.fewer_side()) <
        kRefitKeepFraction * static_cast<double>(count.fewer_side())) {
      break;
    }
    result.circle = refit;
    count = refit_count;
    result.inlier.swap(refit_inlier);
  }
  result.inliers = count.total();
  result.inliers_low = count.low;
  result.inliers_high = count.high;
  result.rms_m = radial_rms_m(points, result.circle, result.inlier);
  return result;
}

double radial_rms_m(const std::vector<Eigen::Vector2d>& points, const Circle& circle,
                    const std::vector<std::uint8_t>& mask) {
  double sum_sq = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!selected(mask, i)) continue;
    const double e = (points[i] - circle.centre).norm() - circle.radius;
    sum_sq += e * e;
    ++count;
  }
  return count == 0 ? 0.0 : std::sqrt(sum_sq / static_cast<double>(count));
}

}  // namespace flisp::ugv

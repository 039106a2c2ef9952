#include "components/ugv_planner/centreline.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace flisp::ugv {

namespace {

// One wall's centreline samples (x strictly increasing), and their weights.
struct OffsetCurve {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> weights;

  // Linear between the samples around x, along the end segments beyond them.
  void at(double x, double* y, double* weight) const {
    if (points.size() == 1) {
      *y = points[0].y();
      *weight = weights[0];
      return;
    }
    std::size_t k = 1;
    while (k + 1 < points.size() && points[k].x() < x) ++k;
    const Eigen::Vector2d& a = points[k - 1];
    const Eigen::Vector2d& b = points[k];
    const double f = (x - a.x()) / (b.x() - a.x());
    *y = a.y() + f * (b.y() - a.y());
    const double g = std::clamp(f, 0.0, 1.0);
    *weight = weights[k - 1] + g * (weights[k] - weights[k - 1]);
  }
};

// Each wall point moved `radius_m` along the wall's inward normal (its tangent from
// the neighbouring points turned towards the tunnel: right for the left wall).
OffsetCurve offset_curve(const std::vector<Eigen::Vector2d>& wall,
                         const std::vector<double>& weights, double radius_m, double inward) {
  OffsetCurve curve;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const Eigen::Vector2d tangent =
        wall[std::min(i + 1, wall.size() - 1)] - wall[i == 0 ? 0 : i - 1];
    if (!(tangent.norm() > 0.0)) continue;
    const Eigen::Vector2d normal = inward * Eigen::Vector2d(-tangent.y(), tangent.x()).normalized();
    const Eigen::Vector2d sample = wall[i] + radius_m * normal;
    if (!curve.points.empty() && sample.x() <= curve.points.back().x()) continue;
    curve.points.push_back(sample);
    curve.weights.push_back(weights[i]);
  }
  return curve;
}

}  // namespace

std::vector<Eigen::Vector2d> centreline(const FittedBoundaries& boundaries, double radius_m) {
  const std::vector<Eigen::Vector2d>& left = boundaries.left;
  const std::vector<Eigen::Vector2d>& right = boundaries.right;
  if (left.size() != right.size() || boundaries.left_weight.size() != left.size() ||
      boundaries.right_weight.size() != right.size()) {
    throw std::invalid_argument("centreline: the left edge has " + std::to_string(left.size()) +
                                " points and the right " + std::to_string(right.size()) +
                                "; eq. (9) pairs them one to one");
  }
  const OffsetCurve from_left = offset_curve(left, boundaries.left_weight, radius_m, -1.0);
  const OffsetCurve from_right = offset_curve(right, boundaries.right_weight, radius_m, +1.0);
  std::vector<Eigen::Vector2d> path;
  const std::size_t count = std::min(boundaries.path_points, left.size());
  path.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d middle = 0.5 * (left[i] + right[i]);
    double y_left = middle.y(), y_right = middle.y(), w_left = 0.0, w_right = 0.0;
    if (!from_left.points.empty()) from_left.at(middle.x(), &y_left, &w_left);
    if (!from_right.points.empty()) from_right.at(middle.x(), &y_right, &w_right);
    const double total = w_left + w_right;
    const double y = total > 0.0 ? (w_left * y_left + w_right * y_right) / total : middle.y();
    path.emplace_back(middle.x(), y);  // Eq. (9), paired across the tunnel
  }
  return path;
}

}  // namespace flisp::ugv

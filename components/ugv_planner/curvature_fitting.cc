#include "components/ugv_planner/curvature_fitting.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/QR>

namespace flisp::ugv {

namespace {

std::vector<Eigen::Vector2d> measured_points(const std::vector<EdgePoint>& edge) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& p : edge) {
    if (p.valid) points.emplace_back(p.x_m, p.y_m);
  }
  return points;
}

}  // namespace

const char* to_string(SegmentShape shape) {
  return shape == SegmentShape::curved ? "curved" : "straight";
}

SlopeVariance slope_variance(const std::vector<Eigen::Vector2d>& edge,
                             const CurvatureFitParams& params) {
  SlopeVariance result;
  result.points = edge.size();
  if (edge.size() < params.min_edge_points) return result;
  const std::size_t n = edge.size();
  result.spacing =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(params.slope_spacing_fraction *
                                                                    static_cast<double>(n))));
  std::vector<double> slopes;
  for (std::size_t i = 0; i + result.spacing < n; ++i) {
    const double dx = edge[i + result.spacing].x() - edge[i].x();
    if (!(std::abs(dx) > 1e-9)) continue;
    slopes.push_back((edge[i + result.spacing].y() - edge[i].y()) / dx);  // Eq. (6)
  }
  result.slopes = slopes.size();
  if (slopes.size() < params.min_slopes) return result;
  double mean = 0.0;
  for (const double k : slopes) mean += k;
  mean /= static_cast<double>(slopes.size());
  double variance = 0.0;
  for (const double k : slopes) variance += (k - mean) * (k - mean);
  variance /= static_cast<double>(slopes.size());  // Eq. (7)
  result.mean = mean;
  result.variance = variance;
  result.valid = true;
  return result;
}

SegmentShape classify_segment(const SlopeVariance& left, const SlopeVariance& right,
                              const CurvatureFitParams& params) {
  const bool curved = (left.valid && left.variance > params.curve_variance_threshold) ||
                      (right.valid && right.variance > params.curve_variance_threshold);
  return curved ? SegmentShape::curved : SegmentShape::straight;
}

double EdgeModel::value_m(double x_m) const {
  const double s = x_m / x_scale_m;
  double y = 0.0;
  for (int i = degree; i >= 0; --i) y = y * s + coefficients(i);
  return y;
}

double EdgeModel::slope(double x_m) const {
  const double s = x_m / x_scale_m;
  double dy = 0.0;
  for (int i = degree; i >= 1; --i) dy = dy * s + i * coefficients(i);
  return dy / x_scale_m;
}

EdgeModel fit_edge(const std::vector<Eigen::Vector2d>& edge, SegmentShape shape,
                   const CurvatureFitParams& params, double x_scale_m) {
  EdgeModel model;
  model.points = edge.size();
  model.x_scale_m = x_scale_m;
  if (edge.size() < params.min_edge_points) return model;
  model.degree = shape == SegmentShape::curved ? params.curve_degree : 1;  // Eq. (8)
  const Eigen::Index rows = static_cast<Eigen::Index>(edge.size());
  Eigen::MatrixXd a(rows, model.degree + 1);
  Eigen::VectorXd b(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double s = edge[static_cast<std::size_t>(i)].x() / x_scale_m;
    double power = 1.0;
    for (int j = 0; j <= model.degree; ++j) {
      a(i, j) = power;
      power *= s;
    }
    b(i) = edge[static_cast<std::size_t>(i)].y();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < model.degree + 1) return model;
  model.coefficients = qr.solve(b);
  if (!model.coefficients.allFinite()) return model;
  model.rms_m = std::sqrt((a * model.coefficients - b).squaredNorm() / static_cast<double>(rows));
  model.valid = true;
  return model;
}

FittedBoundaries fit_boundaries(const BoundaryBins& bins, double tunnel_diameter_m,
                                const CurvatureFitParams& params) {
  FittedBoundaries fit;
  const std::vector<Eigen::Vector2d> left_points = measured_points(bins.left);
  const std::vector<Eigen::Vector2d> right_points = measured_points(bins.right);
  fit.left_slopes = slope_variance(left_points, params);
  fit.right_slopes = slope_variance(right_points, params);
  fit.shape = classify_segment(fit.left_slopes, fit.right_slopes, params);
  fit.left_model = fit_edge(left_points, fit.shape, params, params.path_horizon_m);
  fit.right_model = fit_edge(right_points, fit.shape, params, params.path_horizon_m);

  std::ostringstream warning;
  if (!fit.left_model.valid || !fit.right_model.valid) {
    const bool none = !fit.left_model.valid && !fit.right_model.valid;
    if (none || !(tunnel_diameter_m > 0.0)) {
      std::ostringstream out;
      out << "no tunnel boundaries ahead: the left edge has " << left_points.size()
          << " continuous boundary points, the right " << right_points.size() << " (need "
          << params.min_edge_points << " in the band z in [" << bins.band_min_z_m << ", "
          << bins.band_max_z_m << "] m)";
      if (!none) out << " and the tunnel diameter is unknown";
      fit.reason = out.str();
      return fit;
    }
    fit.left_from_opposite = !fit.left_model.valid;
    fit.right_from_opposite = !fit.right_model.valid;
    warning << (fit.left_from_opposite ? "left" : "right") << " boundary inferred from the "
            << (fit.left_from_opposite ? "right" : "left") << " one and the tunnel diameter "
            << tunnel_diameter_m << " m (only "
            << (fit.left_from_opposite ? left_points.size() : right_points.size())
            << " continuous points)";
  }

  // E-bar: measured where continuous, inferred elsewhere, out to the horizon.
  double separation_sum = 0.0;
  for (std::size_t j = 0; j < bins.size() && bins.bin_centre_x_m(j) <= params.path_horizon_m; ++j) {
    const double x = bins.bin_centre_x_m(j);
    auto inferred = [&](const EdgeModel& own, const EdgeModel& opposite, double side) {
      if (own.valid) return Eigen::Vector2d(x, own.value_m(x));
      const double slope = opposite.slope(x);
      return Eigen::Vector2d(
          x, opposite.value_m(x) + side * tunnel_diameter_m * std::sqrt(1.0 + slope * slope));
    };
    const bool left_measured = !fit.left_from_opposite && bins.left[j].valid;
    const bool right_measured = !fit.right_from_opposite && bins.right[j].valid;
    fit.left.push_back(left_measured ? Eigen::Vector2d(bins.left[j].x_m, bins.left[j].y_m)
                                     : inferred(fit.left_model, fit.right_model, +1.0));
    fit.right.push_back(right_measured ? Eigen::Vector2d(bins.right[j].x_m, bins.right[j].y_m)
                                       : inferred(fit.right_model, fit.left_model, -1.0));
    fit.left_measured.push_back(left_measured);
    fit.right_measured.push_back(right_measured);
    separation_sum += fit.left.back().y() - fit.right.back().y();
  }
  if (fit.left.empty()) {
    fit.reason = "no bin lies within the path horizon";
    return fit;
  }
  fit.mean_separation_m = separation_sum / static_cast<double>(fit.left.size());
  if (tunnel_diameter_m > 0.0 &&
      std::abs(fit.mean_separation_m - tunnel_diameter_m) >
          params.edge_separation_tolerance_fraction * tunnel_diameter_m) {
    if (warning.tellp() > 0) warning << "; ";
    warning << "the boundaries are " << fit.mean_separation_m << " m apart on average, the tunnel "
            << "diameter is " << tunnel_diameter_m << " m";
  }
  fit.warning = warning.str();
  fit.valid = true;
  return fit;
}

FittedBoundaries straight_boundaries(const BoundaryBins& bins, double axis_y_m, double radius_m,
                                     const CurvatureFitParams& params) {
  FittedBoundaries fit;
  fit.shape = SegmentShape::straight;
  for (std::size_t j = 0; j < bins.size() && bins.bin_centre_x_m(j) <= params.path_horizon_m; ++j) {
    const double x = bins.bin_centre_x_m(j);
    fit.left.emplace_back(x, axis_y_m + radius_m);
    fit.right.emplace_back(x, axis_y_m - radius_m);
    fit.left_measured.push_back(bins.left[j].valid);
    fit.right_measured.push_back(bins.right[j].valid);
  }
  if (fit.left.empty()) {
    fit.reason = "no bin lies within the path horizon";
    return fit;
  }
  fit.mean_separation_m = 2.0 * radius_m;
  std::ostringstream warning;
  warning << "the tunnel boundaries ahead are not in view; the path follows the axis of the "
             "walls beside the vehicle, straight";
  fit.warning = warning.str();
  fit.valid = true;
  return fit;
}

}  // namespace flisp::ugv

#include "components/ugv_planner/curvature_fitting.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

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

double EdgeModel::second_derivative(double x_m) const {
  const double s = x_m / x_scale_m;
  double d2y = 0.0;
  for (int i = degree; i >= 2; --i) d2y = d2y * s + i * (i - 1) * coefficients(i);
  return d2y / (x_scale_m * x_scale_m);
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

namespace {

// One edge's points where its bins have none. In a gap between two measured points:
// the cubic Hermite through them with the edge's slopes there (bin 0's is 0: the
// aligned frame's x is the walls' direction beside the LiDAR, eq. 1; elsewhere the
// slope to the nearest measured point at least a bin step away from the gap), which
// bridges a straight
// run as straight and an arc as an arc, where the edge's one model over both would
// bulge by decimetres. Beyond the measured run: from the last (first) measured
// point along the edge's slope there, with the model's curvature, so the
// extrapolation continues the data (the model's own slope there can differ: a
// quadratic over an S-bend). Weight exp(-(d / L)^2) at a distance d from the
// nearest measured point, L = extrapolation_weight_length_m: a far wall point seen
// across a long gap (a bend's inner wall reappearing) does not make the gap sure.
class EdgeInference {
 public:
  EdgeInference(const std::vector<EdgePoint>& edge, const EdgeModel& model, double length_m,
                double baseline_m)
      : model_(model), length_m_(length_m), baseline_m_(baseline_m) {
    for (std::size_t j = 0; j < edge.size(); ++j) {
      if (edge[j].valid) measured_.push_back({j, edge[j].x_m, edge[j].y_m});
    }
  }

  // The inferred point at x and its weight.
  std::pair<double, double> at(double x) const {
    if (measured_.empty()) return {model_.value_m(x), 1.0};
    const std::size_t last = measured_.size() - 1;
    if (x <= measured_.front().x) {
      return {continued(measured_.front(), slope_ahead(0, true), x),
              weight(measured_.front().x - x)};
    }
    if (x >= measured_[last].x) {
      return {continued(measured_[last], slope_behind(last, true), x),
              weight(x - measured_[last].x)};
    }
    std::size_t k = 1;
    while (measured_[k].x < x) ++k;
    const Sample& a = measured_[k - 1];
    const Sample& b = measured_[k];
    const double h = b.x - a.x;
    const double t = (x - a.x) / h;
    const double slope_a = a.bin == 0 ? 0.0 : slope_behind(k - 1, false);
    const double slope_b = slope_ahead(k, false);
    const double t2 = t * t, t3 = t2 * t;
    return {(2 * t3 - 3 * t2 + 1) * a.y + (t3 - 2 * t2 + t) * h * slope_a +
                (-2 * t3 + 3 * t2) * b.y + (t3 - t2) * h * slope_b,
            weight(std::min(x - a.x, b.x - x))};
  }

 private:
  struct Sample {
    std::size_t bin;
    double x;
    double y;
  };
  // The edge's slope at measured point k from the nearest measured point at least
  // the baseline (a bin step) before it, or after it (two extremes of neighbouring
  // bins can lie centimetres apart in x, and their slope is noise): the secant's
  // slope, the edge's halfway between them. For an extrapolation (`at_point`) it is
  // moved to point k with the model's curvature (exact on a parabola); a gap's
  // bridge takes it as it is (the model's curvature is wrong over a straight run
  // into a bend). The model's slope without such a point.
  double slope_behind(std::size_t k, bool at_point) const {
    for (std::size_t i = k; i-- > 0;) {
      if (measured_[k].x - measured_[i].x >= baseline_m_) return slope_of(k, i, at_point);
    }
    return model_.slope(measured_[k].x);
  }
  double slope_ahead(std::size_t k, bool at_point) const {
    for (std::size_t i = k + 1; i < measured_.size(); ++i) {
      if (measured_[i].x - measured_[k].x >= baseline_m_) return slope_of(k, i, at_point);
    }
    return model_.slope(measured_[k].x);
  }
  double slope_of(std::size_t k, std::size_t other, bool at_point) const {
    const Sample& a = measured_[k];
    const Sample& b = measured_[other];
    const double secant = (b.y - a.y) / (b.x - a.x);
    return at_point ? secant - 0.5 * model_.second_derivative(a.x) * (b.x - a.x) : secant;
  }
  // Beyond the measured run: from the end point along the measured slope there,
  // bending with the model's second derivative (eq. 8's curvature).
  double continued(const Sample& end, double end_slope, double x) const {
    const double d = x - end.x;
    return end.y + end_slope * d + 0.5 * model_.second_derivative(end.x) * d * d;
  }
  double weight(double distance_m) const {
    const double d = distance_m / length_m_;
    return std::exp(-d * d);
  }
  const EdgeModel& model_;
  double length_m_;
  double baseline_m_;
  std::vector<Sample> measured_;
};

std::size_t measured_ahead(const std::vector<EdgePoint>& edge) {
  std::size_t count = 0;
  for (std::size_t j = 1; j < edge.size(); ++j) count += edge[j].valid ? 1 : 0;
  return count;
}

}  // namespace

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
    // An edge the continuity stop ended (occluded behind the bend's inner wall) is
    // the designed case; one never seen ahead is a fallback.
    const bool occluded = fit.left_from_opposite ? bins.left_stop_bin < bins.size()
                                                 : bins.right_stop_bin < bins.size();
    const std::size_t seen =
        measured_ahead(fit.left_from_opposite ? bins.left : bins.right);
    if (!occluded || seen == 0) {
      warning << (fit.left_from_opposite ? "left" : "right") << " boundary inferred from the "
              << (fit.left_from_opposite ? "right" : "left") << " one and the tunnel diameter "
              << tunnel_diameter_m << " m (only "
              << (fit.left_from_opposite ? left_points.size() : right_points.size())
              << " continuous points)";
    }
  }

  const EdgeInference left_inference(bins.left, fit.left_model,
                                     params.extrapolation_weight_length_m, bins.step_m);
  const EdgeInference right_inference(bins.right, fit.right_model,
                                      params.extrapolation_weight_length_m, bins.step_m);
  // E-bar: measured where continuous, inferred elsewhere, over every bin (the bins
  // beyond the path's horizon pair the last path points across the tunnel).
  double separation_sum = 0.0;
  std::size_t separations = 0;
  for (std::size_t j = 0; j < bins.size(); ++j) {
    const double x = bins.bin_centre_x_m(j);
    // An edge without a model: the other edge's model shifted by the diameter
    // across its slope; weight 0 (the centreline rests on the other edge there).
    auto opposite = [&](const EdgeModel& other, double side) {
      const double slope = other.slope(x);
      return Eigen::Vector2d(
          x, other.value_m(x) + side * tunnel_diameter_m * std::sqrt(1.0 + slope * slope));
    };
    auto point = [&](const EdgePoint& measured, const EdgeModel& own, const EdgeInference& inference,
                     const EdgeModel& other, double side, double* weight) {
      if (measured.valid) {
        *weight = 1.0;
        return Eigen::Vector2d(measured.x_m, measured.y_m);
      }
      if (!own.valid) {
        *weight = 0.0;
        return opposite(other, side);
      }
      const auto inferred = inference.at(x);
      *weight = inferred.second;
      return Eigen::Vector2d(x, inferred.first);
    };
    double left_weight = 0.0, right_weight = 0.0;
    fit.left.push_back(point(bins.left[j], fit.left_model, left_inference, fit.right_model, +1.0,
                             &left_weight));
    fit.right.push_back(point(bins.right[j], fit.right_model, right_inference, fit.left_model,
                              -1.0, &right_weight));
    fit.left_measured.push_back(bins.left[j].valid);
    fit.right_measured.push_back(bins.right[j].valid);
    fit.left_weight.push_back(left_weight);
    fit.right_weight.push_back(right_weight);
    if (x > params.path_horizon_m) continue;
    ++fit.path_points;
    if (bins.left[j].valid && bins.right[j].valid) {
      // Across the tunnel: the gap in y over the secant of the walls' mean slope.
      const double slope = 0.5 * ((fit.left_model.valid ? fit.left_model.slope(x) : 0.0) +
                                  (fit.right_model.valid ? fit.right_model.slope(x) : 0.0));
      separation_sum += (fit.left.back().y() - fit.right.back().y()) / std::sqrt(1.0 + slope * slope);
      ++separations;
    }
  }
  if (fit.path_points == 0) {
    fit.reason = "no bin lies within the path horizon";
    return fit;
  }
  if (separations > 0) fit.mean_separation_m = separation_sum / static_cast<double>(separations);
  if (tunnel_diameter_m > 0.0 && separations > 0 &&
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
  for (std::size_t j = 0; j < bins.size(); ++j) {
    const double x = bins.bin_centre_x_m(j);
    if (x <= params.path_horizon_m) ++fit.path_points;
    fit.left.emplace_back(x, axis_y_m + radius_m);
    fit.right.emplace_back(x, axis_y_m - radius_m);
    fit.left_measured.push_back(bins.left[j].valid);
    fit.right_measured.push_back(bins.right[j].valid);
    fit.left_weight.push_back(1.0);
    fit.right_weight.push_back(1.0);
  }
  if (fit.path_points == 0) {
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
